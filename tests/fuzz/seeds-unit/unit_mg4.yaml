# examples/unit_mg4.yaml — one MG-4 unit as built: A +3 %, H −1 %, torquer gains +2 % (x)
# and −2 % (y) of the catalog's (Table 1: A 5e-7, H 1.5e-3, K_as 6, K_tq 0.013)
name: MG-4 unit 0127
A: 5.15e-7                          # N·m·s²
H: 1.485e-3                         # N·m·s
angle_sensor_gain: 6.0              # V/rad, both channels
torquer_gain: [0.01326, 0.01274]    # N·m/A, channel x, channel y
# amplifier_gain: omitted — the amplifier built for the design's K (K/(K_as·K_tq))
