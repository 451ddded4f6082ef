# examples/my_adcs.yaml — an ADC module added to the paper's Table 2 for the test-bench plan
adc_modules:
  - name: NI USB-6211          # required
    bits: 16                   # required, integer 1..32
    ranges_v: [10, 5, 1, 0.2]  # required, ± full scale, V
    resolution_mv: [0.305, 0.153, 0.031, 0.006]   # optional, per range (default 2·range/2^bits)
    max_sample_rate_hz: 250000 # required
    note: "datasheet values"   # optional
