"""Load YAML files with PyYAML (a YAML 1.1 reader), print their trees as JSON.

stdin: {"files": [PATH, ...]}; stdout: {"trees": [TREE, ...]}. Floats are written with
repr (shortest round trip), so the caller compares them bit for bit; anything that is not
JSON (dates, ...) becomes {"non_json": TYPE, "text": str(value)}.
"""

import datetime
import json
import sys

import yaml


def plain(v):
    if isinstance(v, dict):
        return {str(k): plain(x) for k, x in v.items()}
    if isinstance(v, list):
        return [plain(x) for x in v]
    if v is None or isinstance(v, (bool, int, float, str)):
        return v
    return {"non_json": type(v).__name__, "text": str(v)}


def main():
    req = json.load(sys.stdin)
    trees = []
    for f in req["files"]:
        with open(f, encoding="utf-8") as fh:
            trees.append(plain(yaml.safe_load(fh)))
    json.dump({"trees": trees}, sys.stdout)


if __name__ == "__main__":
    main()
