generated_by: dtg-synth 0.1.0 from specs/mg4_vendor.yaml; regenerate with `dtg-synth specs/mg4_vendor.yaml`
name: mg4_vendor
gyro: MG-4
controller:
  structure: fixed
  params:
    K: 1.5044322705654876
  num:
  - 0.00468
  - 0.312
  den:
  - 1.5e-8
  - 0.00003
  - 0.015
  - 0.0
requirements:
  bandwidth_hz: 60.0
  gain_margin_db: 10.0
  phase_margin_deg: 45.0
  cross_error_at_hz: 20.0
  peak_db: 3.0
status: met
objective:
  name: min_cross_error
  value: 6.4918983651257385
  unit: '%'
checks:
- requirement: stable
  kind: max
  limit: 0.0
  value: -26.40705066778634
  unit: 1/s
  met: true
  note: max real part of the closed-loop poles; stable if < 0
- requirement: bandwidth_hz
  kind: min
  limit: 60.0
  value: 87.69230442453889
  unit: Hz
  met: true
  note: -3 dB of the main channel (loop outputs)
- requirement: gain_margin_db
  kind: min
  limit: 10.0
  value: 13.783110957807256
  unit: dB
  met: true
  note: loop-at-a-time, minimum over phase crossovers, at 148.2 Hz
- requirement: phase_margin_deg
  kind: min
  limit: 45.0
  value: 45.00000000086271
  unit: deg
  met: true
  note: loop-at-a-time, minimum over gain crossovers, at 47.16 Hz
- requirement: peak_db
  kind: max
  limit: 3.0
  value: 2.4947217232255974
  unit: dB
  met: true
  note: max |main| (loop outputs), at 37.80 Hz
active_constraints: []
metrics:
  stable: true
  bandwidth_hz: 87.69230442453889
  bandwidth_above_range: false
  peak_db: 2.4947217232255974
  peak_hz: 37.7984791480007
  gain_margin_db: 13.783110957807256
  gain_margin_hz: 148.16518863250747
  phase_margin_deg: 45.00000000086271
  phase_margin_hz: 47.15851756594422
  simultaneous_gain_margin_db: 11.641919675170032
  simultaneous_phase_margin_deg: 42.46015769008508
  disk_margin_db: 6.337519355077481
  disk_margin_deg: 38.52392015315354
  sensitivity_peak_db: 5.08693820948027
  complementary_peak_db: 2.81309718511463
  min_damping: 0.008855327318539486
  min_decay_rate_per_s: 26.40705066778634
  simultaneous_gain_margin_hz: 148.16518863250747
  simultaneous_phase_margin_hz: 51.58519860503408
  disk_margin_alpha: 0.6988996994258643
  disk_margin_hz: 70.16303639795606
  sensitivity_peak_hz: 79.74380065024414
  complementary_peak_hz: 49.20015330177944
  cross_error_pct:
    '20': 6.4918983651257385
  overshoot_pct: 31.38813811693499
  settling_time_s: 0.034753156931251084
  settling_time_0p1_pct_s: 0.06887132592771118
  peak_time_s: 0.009419709189595242
  poles:
  - re: -86.67111456313039
    im: -0.9941178994624085
    freq_hz: 13.795043661050842
    damping: 0.9999342260113865
  - re: -86.67111456313039
    im: 0.9941178994624085
    freq_hz: 13.795043661050842
    damping: 0.9999342260113865
  - re: -212.5222805340568
    im: -295.32191738823116
    freq_hz: 57.90719892397042
    damping: 0.5841065030371612
  - re: -212.5222805340568
    im: 295.32191738823116
    freq_hz: 57.90719892397042
    damping: 0.5841065030371612
  - re: -251.86602527156927
    im: -393.32795657860595
    freq_hz: 74.33462361417472
    damping: 0.5392604545485936
  - re: -251.86602527156927
    im: 393.32795657860595
    freq_hz: 74.33462361417472
    damping: 0.5392604545485936
  - re: -1422.5335289634572
    im: -80.9356992927055
    freq_hz: 226.7693909901643
    damping: 0.9983853722935292
  - re: -1422.5335289634572
    im: 80.9356992927055
    freq_hz: 226.7693909901643
    damping: 0.9983853722935292
  - re: -26.40705066778634
    im: -2981.9355422028743
    freq_hz: 474.608390528641
    damping: 0.008855327318539486
  - re: -26.40705066778634
    im: 2981.9355422028743
    freq_hz: 474.608390528641
    damping: 0.008855327318539486
  loop_at_a_time:
    gain_margin_db: 13.783110957807256
    gain_margin_hz: 148.16518863250747
    phase_margin_deg: 45.00000000086271
    phase_margin_hz: 47.15851756594422
    gain_crossings:
    - freq_hz: 47.15851756594422
      phase_margin_deg: 45.00000000086271
    - freq_hz: 474.5175292927002
      phase_margin_deg: -108.39529175361724
    - freq_hz: 477.43883369590014
      phase_margin_deg: -179.0217995807305
    phase_crossings:
    - freq_hz: 148.16518863250747
      gain_margin_db: 13.783110957807256
  simultaneous:
    gain_margin_db: 11.641919675170032
    gain_margin_hz: 148.16518863250747
    phase_margin_deg: 42.46015769008508
    phase_margin_hz: 51.58519860503408
    gain_crossings:
    - freq_hz: -43.66953061290695
      phase_margin_deg: -45.65670430310183
    - freq_hz: 51.58519860503408
      phase_margin_deg: 42.46015769008508
    - freq_hz: 472.3302578727357
      phase_margin_deg: -54.043665700102395
    - freq_hz: 482.30746695214907
      phase_margin_deg: 125.26413047712293
    phase_crossings:
    - freq_hz: -148.16518863250744
      gain_margin_db: 17.216446102147323
    - freq_hz: 148.16518863250747
      gain_margin_db: 11.641919675170032
  freq_range_hz:
  - 0.010610329539459692
  - 477464.829275686
catalog_metrics:
  loop:
    K: 0.312
    T1: 0.015
    T2: 0.001
  met: true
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
    overshoot_pct: 27.7709691743405
    settling_time_s: 0.03789509263500446
    settling_time_0p1_pct_s: 0.06277983520279387
    peak_time_s: 0.013652031925690275
    poles:
    - re: -118.75715409605573
      im: -8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -118.75715409605573
      im: 8.868327042755325
      freq_hz: 18.953415215825842
      damping: 0.9972233440088042
    - re: -194.51514517090618
      im: -127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -194.51514517090618
      im: 127.14623420558556
      freq_hz: 36.985056514237876
      damping: 0.8370420320506915
    - re: -314.3458006270751
      im: -196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -314.3458006270751
      im: 196.71001054219664
      freq_hz: 59.017972958197035
      damping: 0.8477025811343081
    - re: -1355.0464849898656
      im: -66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
    - re: -1355.0464849898656
      im: 66.38419095847631
      freq_hz: 215.92099170568602
      damping: 0.9988021289722322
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
      - freq_hz: -31.527867133181104
        phase_margin_deg: -48.99001607041566
      - freq_hz: 35.5523509244601
        phase_margin_deg: 48.19843323505296
      - freq_hz: 474.08712771362644
        phase_margin_deg: -54.16744680531053
      - freq_hz: 480.7137506608522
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
  convex_solves: 0
  clarabel_iterations: 0
  outer_iterations: 0
  evaluations: 164
  grid_refinements: 0
  grid_points: 0
