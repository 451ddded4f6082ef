
def ss_of(d, name):
    """A python-control state-space system from one of the dicts above."""
    return control.ss(d["A"], d["B"], d["C"], d["D"], states=d["states"],
                      inputs=d["inputs"], outputs=d["outputs"], name=name)


def wrap_deg(x):
    y = math.fmod(x, 360.0)
    if y <= -180.0:
        y += 360.0
    elif y > 180.0:
        y -= 360.0
    return y
