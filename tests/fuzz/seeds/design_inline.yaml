name: inline-demo
gyro: {name: my-dtg, A: 5.0e-7, H: 1.5e-3, angle_sensor_gain: 6.0,
       torquer_gain: 1.3e-2, amplifier_gain: 4.0, rate_range_dps: 150}
loop:
  K: 0.312
  T1: 0.015
  T2: 0.001
compensator:
  num: [3.3333e-4, 0]
  den: [1.0e-4, 1]
requirements:
  cross_error_pct: 5
  cross_error_band_hz: [0, 20]
status: met
metrics: {stable: true}
