generated_by: dtg-synth 0.1.0 from specs/mg4_robust.yaml; regenerate with `dtg-synth specs/mg4_robust.yaml`
name: mg4_robust
gyro: MG-4
controller:
  structure: pi_double_lag
  params:
    K: 0.5548487398883176
    T1: 0.05130972681566553
    T2: 0.0007831731890163141
  num:
  - 0.028469137267685837
  - 0.5548487398883176
  den:
  - 3.147134655892123e-8
  - 0.00008036880475556132
  - 0.05130972681566553
  - 0.0
  implied_amplifier_gain_a_per_v: 7.113445383183559
loop:
  K: 0.5548487398883176
  T1: 0.05130972681566553
  T2: 0.0007831731890163141
compensator:
  num:
  - 2.6756693456236777e-6
  - 0.00035647872896553623
  - 0.00046515884934028725
  den:
  - 0.000023555353182957822
  - 0.00970677148859657
  - 1.0
compensator_discrete:
  method: tustin
  sample_rate_hz: 10000.0
  form: C(z) = (b0 + b1 z^-1 + ...)/(1 + a1 z^-1 + ...); y[k] = sum b_i x[k-i] - sum_{i>=1} a_i y[k-i]
  b:
  - 0.11202732449785743
  - -0.22257179576870553
  - 0.11054466473885932
  a:
  - 1.0
  - -1.959211856780274
  - 0.9596277749371024
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_pct: 0.35
  cross_error_at_hz: 20.0
  peak_db: 3.0
  disk_margin_deg: 40.0
  sensitivity_peak_db: 4.5
  complementary_peak_db: 4.5
  settling_time_s: 0.2
  settling_band_pct: 0.1
  cross_error_band_hz:
  - 0.1
  - 20.0
status: met
objective:
  name: min_cross_error
  value: 4.7459928163692435
  unit: '%'
implied_amplifier_gain_a_per_v: 7.113445383183559
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -20.599983537636454
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 100.90742110270162
  unit: Hz
  met: true
  note: -3 dB of the main channel (compensated outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 14.503758198141853
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 200.1 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 57.07767932621712
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 55.27 Hz
- requirement: cross_error_pct
  kind: max
  limit: 0.35
  value: 0.06361066664489894
  unit: '%'
  met: true
  note: worst over [0.1, 20] Hz, at 3.820 Hz (compensated outputs)
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 0.5960096704544977
  unit: dB
  met: true
  note: max |main| (compensated outputs), at 36.55 Hz
- requirement: disk_margin_deg
  kind: min
  limit: 40.0
  value: 43.42351980253737
  unit: deg
  met: true
  note: balanced disk margin of the 2×2 loop, alpha = 0.7964, at 467.8 Hz
- requirement: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.304967691193349
  unit: dB
  met: true
  note: max sigma_max of (I + L)^-1, 2×2 loop, at 114.1 Hz
- requirement: complementary_peak_db
  kind: max
  limit: 4.5
  value: 3.2168137205239757
  unit: dB
  met: true
  note: max sigma_max of L (I + L)^-1, 2×2 loop, at 470.6 Hz
- requirement: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1989981788521798
  unit: s
  met: true
  note: main-channel unit step (compensated outputs) to ±0.1000 %
active_constraints:
- constraint: sensitivity_peak_db
  kind: max
  limit: 4.5
  value: 4.304967691193349
  unit: dB
  sensitivity: -0.04238015996917649
  sensitivity_unit: '% per dB'
  relaxed_limit: 4.95
  objective_change: -0.01907107198612942
- constraint: settling_time_s
  kind: max
  limit: 0.2
  value: 0.1989981788521798
  unit: s
  sensitivity: -3.569704988450718
  sensitivity_unit: '% per s'
  relaxed_limit: 0.22000000000000003
  objective_change: -0.07139409976901437
metrics:
  stable: true
  bandwidth_hz: 100.90742110270162
  bandwidth_above_range: false
  peak_db: 0.5960096704544977
  peak_hz: 36.550891046580084
  gain_margin_db: 14.503758198141853
  gain_margin_hz: 200.09218038223682
  phase_margin_deg: 57.07767932621712
  phase_margin_hz: 55.27386120469046
  simultaneous_gain_margin_db: 11.794933599338327
  simultaneous_phase_margin_deg: 43.430236079316046
  disk_margin_db: 7.322055411505801
  disk_margin_deg: 43.42351980253737
  sensitivity_peak_db: 4.304967691193349
  complementary_peak_db: 3.2168137205239757
  min_damping: 0.014444364765882503
  min_decay_rate_per_s: 20.599983537636454
  simultaneous_gain_margin_hz: 200.09218038223688
  simultaneous_phase_margin_hz: 467.9326850422907
  disk_margin_alpha: 0.7963722089689325
  disk_margin_hz: 467.77990854678865
  sensitivity_peak_hz: 114.14285173128093
  complementary_peak_hz: 470.6030538782484
  cross_error_pct:
    '20': 0.006812314212099947
  overshoot_pct: 12.65738442675568
  settling_time_s: 0.053683503776046866
  settling_time_0p1_pct_s: 0.1989981788521798
  peak_time_s: 0.0076686426887430745
  loop_cross_error_pct:
    '20': 4.7459928163692435
  loop_bandwidth_hz: 99.63579693137656
  loop_peak_db: 0.6103781247321454
  loop_peak_hz: 35.31130089247386
  loop_overshoot_pct: 12.519445267159016
  loop_settling_time_s: 0.05367434542913509
  loop_settling_time_0p1_pct_s: 0.19899318908875377
  poles:
  - re: -20.599983537636454
    im: -0.008530106045668938
    freq_hz: 3.2785894887079086
    damping: 0.9999999142675841
  - re: -20.599983537636454
    im: 0.008530106045668938
    freq_hz: 3.2785894887079086
    damping: 0.9999999142675841
  - re: -316.9116898877105
    im: -374.0806124032395
    freq_hz: 78.02964884424189
    damping: 0.6463961163008229
  - re: -316.9116898877105
    im: 374.0806124032395
    freq_hz: 78.02964884424189
    damping: 0.6463961163008229
  - re: -383.49882310044853
    im: -534.3602404208249
    freq_hz: 104.68139945404954
    damping: 0.583061878086113
  - re: -383.49882310044853
    im: 534.3602404208249
    freq_hz: 104.68139945404954
    damping: 0.583061878086113
  - re: -1789.9633470986707
    im: -118.89988375906597
    freq_hz: 285.50932804089956
    damping: 0.997801075708664
  - re: -1789.9633470986707
    im: 118.89988375906597
    freq_hz: 285.50932804089956
    damping: 0.997801075708664
  - re: -42.73972579949769
    im: -2958.611725635429
    freq_hz: 470.9268103952283
    damping: 0.014444364765882503
  - re: -42.73972579949769
    im: 2958.611725635429
    freq_hz: 470.9268103952283
    damping: 0.014444364765882503
  loop_at_a_time:
    gain_margin_db: 14.503758198141853
    gain_margin_hz: 200.09218038223682
    phase_margin_deg: 57.07767932621712
    phase_margin_hz: 55.27386120469046
    gain_crossings:
    - freq_hz: 55.27386120469046
      phase_margin_deg: 57.07767932621712
    - freq_hz: 470.72449683223266
      phase_margin_deg: -87.35307530081946
    - freq_hz: 477.37936510502635
      phase_margin_deg: -178.46635758167096
    phase_crossings:
    - freq_hz: 200.09218038223682
      gain_margin_db: 14.503758198141853
  simultaneous:
    gain_margin_db: 11.794933599338327
    gain_margin_hz: 200.09218038223688
    phase_margin_deg: 43.430236079316046
    phase_margin_hz: 467.9326850422907
    gain_crossings:
    - freq_hz: -50.284444671292306
      phase_margin_deg: -58.67381309361508
    - freq_hz: 61.97344877738103
      phase_margin_deg: 53.215414306500975
    - freq_hz: 467.9326850422907
      phase_margin_deg: -43.430236079316046
    - freq_hz: 486.0692552019476
      phase_margin_deg: 135.01247950262655
    phase_crossings:
    - freq_hz: -200.09218038223688
      gain_margin_db: 19.552577771404618
    - freq_hz: 200.09218038223688
      gain_margin_db: 11.794933599338327
  freq_range_hz:
  - 0.0031018474072893186
  - 477464.829275686
band_cross_error:
  band_hz:
  - 0.1
  - 20.0
  loop_worst_pct: 4.7459928163692435
  loop_worst_at_hz: 20.0
  compensated_worst_pct: 0.06361066664489894
  compensated_worst_at_hz: 3.8204274811018033
robust:
  tolerances:
    A_pct: 5.0
    H_pct: 2.0
    K_pct: 0.0
  design_plants: 5
  samples_per_axis: 9
  samples: 81
  all_stable: true
  worst_checks:
  - requirement: stable
    kind: max
    limit: 0.0
    value: -20.575197998748177
    unit: 1/s
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: bandwidth_hz
    kind: min
    limit: 60.0
    value: 98.78699543365548
    unit: Hz
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: gain_margin_db
    kind: min
    limit: 10.0
    value: 13.977573356379018
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: phase_margin_deg
    kind: min
    limit: 45.0
    value: 56.60851493649173
    unit: deg
    met: true
    note: loop-at-a-time, minimum over gain crossovers, at 56.25 Hz
  - requirement: cross_error_pct
    kind: max
    limit: 0.35
    value: 0.3344387697786083
    unit: '%'
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  - requirement: peak_db
    kind: max
    limit: 3.0
    value: 0.6289895044114656
    unit: dB
    met: true
    note: max |main| (compensated outputs), at 39.57 Hz
  - requirement: disk_margin_deg
    kind: min
    limit: 40.0
    value: 40.27492372462796
    unit: deg
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: sensitivity_peak_db
    kind: max
    limit: 4.5
    value: 4.494469223980366
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: complementary_peak_db
    kind: max
    limit: 4.5
    value: 3.738680192818035
    unit: dB
    met: true
    note: worst over the box at A×1.0500, H×0.9800, K×1.0000
  - requirement: settling_time_s
    kind: max
    limit: 0.2
    value: 0.19990500550155926
    unit: s
    met: true
    note: worst over the box at A×0.9500, H×1.0200, K×1.0000
  worst_band_cross_pct: 0.3344387697786083
  worst_band_cross_at:
    A_factor: 0.95
    H_factor: 1.02
    K_factor: 1.0
    freq_hz: 19.530022964048623
catalog_metrics:
  loop:
    K: 0.312
    T1: 0.015
    T2: 0.001
  met: false
  metrics:
    stable: true
    bandwidth_hz: 60.29307754702355
    bandwidth_above_range: false
    peak_db: 2.4842353338988357
    peak_hz: 20.985891093680184
    gain_margin_db: 17.409759620127346
    gain_margin_hz: 148.16518863250744
    phase_margin_deg: 48.99025835440469
    phase_margin_hz: 33.358138864812624
    simultaneous_gain_margin_db: 15.189372487356279
    simultaneous_phase_margin_deg: 48.19843323505296
    disk_margin_db: 8.080322269610981
    disk_margin_deg: 46.94721659793652
    sensitivity_peak_db: 3.598347963577071
    complementary_peak_db: 2.525966548509305
    min_damping: 0.005801673807188284
    min_decay_rate_per_s: 17.335415116096602
    simultaneous_gain_margin_hz: 148.16518863250747
    simultaneous_phase_margin_hz: 35.5523509244601
    disk_margin_alpha: 0.8685295529588657
    disk_margin_hz: 46.68720845868136
    sensitivity_peak_hz: 63.73219677306775
    complementary_peak_hz: -20.405279074852995
    cross_error_pct:
      '20': 7.41290218562352
    overshoot_pct: 27.770969174340564
    settling_time_s: 0.03789509263500436
    settling_time_0p1_pct_s: 0.06277983520279384
    peak_time_s: 0.013652031957403728
    poles:
    - re: -118.75715409605601
      im: -8.868327042753902
      freq_hz: 18.95341521582587
      damping: 0.997223344008805
    - re: -118.75715409605601
      im: 8.868327042753902
      freq_hz: 18.95341521582587
      damping: 0.997223344008805
    - re: -194.51514517090595
      im: -127.14623420558564
      freq_hz: 36.985056514237854
      damping: 0.837042032050691
    - re: -194.51514517090595
      im: 127.14623420558564
      freq_hz: 36.985056514237854
      damping: 0.837042032050691
    - re: -314.34580062707425
      im: -196.710010542195
      freq_hz: 59.01797295819678
      damping: 0.8477025811343094
    - re: -314.34580062707425
      im: 196.710010542195
      freq_hz: 59.01797295819678
      damping: 0.8477025811343094
    - re: -1355.0464849898658
      im: -66.38419095847216
      freq_hz: 215.92099170568602
      damping: 0.9988021289722323
    - re: -1355.0464849898658
      im: 66.38419095847216
      freq_hz: 215.92099170568602
      damping: 0.9988021289722323
    - re: -17.335415116096602
      im: -2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188284
    - re: -17.335415116096602
      im: 2987.952087579125
      freq_hz: 475.55534798566407
      damping: 0.005801673807188284
    loop_at_a_time:
      gain_margin_db: 17.409759620127346
      gain_margin_hz: 148.16518863250744
      phase_margin_deg: 48.99025835440469
      phase_margin_hz: 33.358138864812624
      gain_crossings:
      - freq_hz: 33.358138864812624
        phase_margin_deg: 48.99025835440469
      - freq_hz: 475.51657052736084
        phase_margin_deg: -108.53510966371584
      - freq_hz: 477.4533457911128
        phase_margin_deg: -179.3511558322718
      phase_crossings:
      - freq_hz: 148.16518863250744
        gain_margin_db: 17.409759620127346
    simultaneous:
      gain_margin_db: 15.189372487356279
      gain_margin_hz: 148.16518863250747
      phase_margin_deg: 48.19843323505296
      phase_margin_hz: 35.5523509244601
      gain_crossings:
      - freq_hz: -31.527867133181097
        phase_margin_deg: -48.99001607041566
      - freq_hz: 35.5523509244601
        phase_margin_deg: 48.19843323505296
      - freq_hz: 474.08712771362644
        phase_margin_deg: -54.16744680531053
      - freq_hz: 480.71375066085227
        phase_margin_deg: 125.3729704598205
      phase_crossings:
      - freq_hz: -148.16518863250747
        gain_margin_db: 20.763898914333573
      - freq_hz: 148.16518863250747
        gain_margin_db: 15.189372487356279
    freq_range_hz:
    - 0.010610329539459692
    - 477464.829275686
search_record:
  convex_solves: 136
  clarabel_iterations: 0
  outer_iterations: 12
  evaluations: 756
  grid_refinements: 0
  grid_points: 862
