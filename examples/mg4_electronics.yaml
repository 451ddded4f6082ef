# examples/mg4_electronics.yaml — the MG-4 catalog loop with its rebalance electronics:
# pickoff noise, ADC, DAC and torquer limit (`dtg-synth verify examples/mg4_electronics.yaml`).
name: mg4-electronics
gyro: MG-4
loop:                                 # the catalog loop (paper, Table 1)
  K: 0.312                            # N·m/rad
  T1: 0.015                           # s
  T2: 0.001                           # s
electronics:
  pickoff_noise_rad_per_rthz: 5.0e-8  # white, one-sided, each axis (about 0.01 arcsec/√Hz)
  adc_bits: 16                        # ADC of the pickoff (enters on a sampled loop) ...
  adc_range_rad: 2.0e-3               # ... over ± 2 mrad of rotor angle
  dac_bits: 16                        # torque DAC over ± the torque limit
  torquer_current_limit_a: 0.35       # A; times K_tq = 1.3e-2 N·m/A
  noise_band_hz: [0.1, 100]           # Hz, the band the rms is taken over
requirements:
  rate_noise_dps_rms: 0.01            # max, rms rate noise over the band, °/s
  rate_range_dps: 150                 # min, largest measurable rate (torque limit / H), °/s
