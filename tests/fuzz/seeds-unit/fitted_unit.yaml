# dtg-synth calibrate: the fitted parameters of one unit, 95 % intervals
# (docs/calibration.md)
record: "r.csv"
design: "results/mg4/design.yaml"
chi2_per_dof: 1.2644456285899284e+0
dof: 35
torquer_gain_x_assumed: 1.3e-2   # N·m/A, the design's (see below)
fitted:
  # identified by the voltages alone
  A_over_H: {value: 3.4685463907889057e-4, ci95: [3.467371142185157e-4, 3.4697220377374595e-4]}   # s
  K_x_over_H: {value: 2.5684364975486255e+2, ci95: [2.568324745505245e+2, 2.568548254454521e+2]}   # 1/s
  K_y_over_H: {value: 2.4676399708929378e+2, ci95: [2.4675402466087718e+2, 2.4677396992074057e+2]}   # 1/s
  H_over_K_tq_x: {value: 1.119908654895612e-1, ci95: [1.1199033737790129e-1, 1.1199139360371152e-1]}   # A·s/rad
  H_over_K_tq_y: {value: 1.1656226786710648e-1, ci95: [1.1656173989793243e-1, 1.1656279583867196e-1]}   # A·s/rad
  K_as_K_amp_x: {value: 2.876414263154478e+1, ci95: [2.8762878830076335e+1, 2.876540648854293e+1]}   # A/rad
  K_as_K_amp_y: {value: 2.876337112868014e+1, ci95: [2.876219710729255e+1, 2.8764545197989186e+1]}   # A/rad
  # with K_tq,x = torquer_gain_x_assumed: A, H, K_x, K_y and K_tq,y are known
  # only up to the common factor K_tq,x(true)/torquer_gain_x_assumed
  A: {value: 5.04979165983686e-7, ci95: [5.048080558936712e-7, 5.05150334073296e-7]}   # N·m·s²
  H: {value: 1.4558812513642946e-3, ci95: [1.4558743859127152e-3, 1.4558881168482494e-3]}   # N·m·s
  K_x: {value: 3.739338542100821e-1, ci95: [3.739174247909922e-1, 3.7395028435105804e-1]}   # N·m/rad
  K_y: {value: 3.592590768740163e-1, ci95: [3.5924446043788094e-1, 3.5927369390484487e-1]}   # N·m/rad
  K_tq_y: {value: 1.2490158933971303e-2, ci95: [1.2490077264860235e-2, 1.249024060361638e-2]}   # N·m/A
compensator:   # unit-specific, on the fitted model; x_c = x + C·y, y_c = y − C·x
  num: [-4.715080906847153e-7, 3.442701289259636e-4, -1.73262303560095e-4]
  den: [1.8112257871594728e-6, 2.691635775627507e-3, 1.0e+0]
predicted_worst_cross_error_pct: 4.10190875616631e-2   # 0.1-20 Hz, both axes, fitted model
verified:   # 2×2 verifier (verify::unit) on the fitted model, design's T1, T2, with the unit compensator above if any
  stable: true
  max_real_pole_per_s: -3.377532252242905e+0
  loop_at_a_time:   # one channel broken at its torquer, the other closed
    x: {gain_margin_db: 1.8070077861703634e+1, gain_margin_hz: 2.185613499421525e+2, phase_margin_deg: 6.898975551467484e+1, phase_margin_hz: 3.973823768177875e+1}
    y: {gain_margin_db: 1.8406098803201832e+1, gain_margin_hz: 2.1856134994215245e+2, phase_margin_deg: 6.969149949473706e+1, phase_margin_hz: 3.824106419937516e+1}
  disk_margin_deg: 3.8240554479838075e+1
  sensitivity_peak_db: 4.210301196818842e+0
  complementary_peak_db: 4.133059543606198e+0
  worst_cross_error_pct: {x: 4.101908756166328e-2, y: 4.101908728418758e-2}   # 0.1-20 Hz, compensated outputs
