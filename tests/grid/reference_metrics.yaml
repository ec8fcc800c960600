# Reference outcomes of the plan grid (tests/grid/test_plan_grid.cpp), one per registered
# front-end/optimizer/scene preset/radius mode. Written by
#   MORPHPLAN_UPDATE_REFERENCES=1 build/tests/grid/test_grid --gtest_filter='Registered/PlanGrid.*'
# and reviewed in the diff. An expected failure needs a `reason:` written by a person.
# Every run is seeded and ended by work limits, so one build reproduces these bit for bit; the
# tolerance only absorbs last-digit differences between compilers and CPUs.

tolerance: {relative: 1e-06, absolute: 1e-09}
combinations:
  kinodynamic_astar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.88491346581404
      energy_kj: 4.178810081324961
      frontend_cost: 99.02594513579392
      frontend_expanded_nodes: 12
      frontend_path_length_m: 5.999999999999998
      max_acc: 0.5905077963552819
      max_speed: 1.0002814164671145
      min_clearance_m: 0.013269637471479774
      pce: 0.9877228785003365
      rce: 0.0005315255299409151
      sorr: 1.4851898594046187
      time_cost: 8.88491346581404
      total_cost: 11.358357729248937
  kinodynamic_astar/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.768633378128513
      energy_kj: 4.201128413420009
      frontend_cost: 107.93536726722047
      frontend_expanded_nodes: 8
      frontend_path_length_m: 5.999999999999998
      max_acc: 0.5560406133380128
      max_speed: 1.0003251279154592
      min_clearance_m: 0.03208760036525469
      pce: 0.9769773643598746
      rce: 0
      sorr: 2.1986086206522573
      time_cost: 8.768633378128513
      total_cost: 11.944219363140645
  kinodynamic_astar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: search space exhausted
    attempts: 0
  kinodynamic_astar/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.710540204429496
      energy_kj: 4.3383845419434435
      frontend_cost: 118.95921668659557
      frontend_expanded_nodes: 8
      frontend_path_length_m: 5.999999999999998
      max_acc: 0.5715045468393438
      max_speed: 1.0001964021124148
      min_clearance_m: 0.032069639860217096
      pce: 1.0661153148841698
      rce: 0
      sorr: 3.7564828266447448
      time_cost: 8.710540204429496
      total_cost: 13.53313834595841
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 11.074524121746368
      energy_kj: 4.406928869108029
      frontend_cost: 129.43839950712533
      frontend_expanded_nodes: 54
      frontend_path_length_m: 14.269041790595905
      max_acc: 0.7017601147594775
      max_speed: 2.0000361268436895
      min_clearance_m: 0.041371544607447436
      pce: 1.2471653247855223
      rce: 0.1892355277903283
      sorr: 0.6231207246102424
      time_cost: 11.074524121746368
      total_cost: 13.13404569893246
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.188704272697665
      energy_kj: 6.124125311305024
      frontend_cost: 175.22173167963246
      frontend_expanded_nodes: 1830
      frontend_path_length_m: 16.1218483326832
      max_acc: 0.7122292992575345
      max_speed: 1.6848029812726437
      min_clearance_m: 0.03742386571265405
      pce: 3.3785400330305166
      rce: 0
      sorr: 1.7204608083197057
      time_cost: 15.188704272697665
      total_cost: 20.28770511404789
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 18.766151291330694
      energy_kj: 7.372223408786262
      frontend_cost: 161.7109104054412
      frontend_expanded_nodes: 343
      frontend_path_length_m: 16.61230148827538
      max_acc: 0.732175180360492
      max_speed: 1.6436910206927957
      min_clearance_m: 0.03572951820929739
      pce: 3.720658953899735
      rce: 0
      sorr: 0
      time_cost: 18.766151291330694
      total_cost: 22.48681024523043
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.740012160311643
      energy_kj: 5.940317627559332
      frontend_cost: 177.21561211650328
      frontend_expanded_nodes: 507
      frontend_path_length_m: 15.73400390043219
      max_acc: 0.8428290331497399
      max_speed: 1.887004029555164
      min_clearance_m: 0.03811424339811788
      pce: 3.897320325692434
      rce: 0
      sorr: 5.925478616338885
      time_cost: 13.740012160311643
      total_cost: 23.562811102342962
  kinodynamic_astar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.187043963156105
      energy_kj: 3.2255385584070457
      frontend_cost: 73.24940274224384
      frontend_expanded_nodes: 17
      frontend_path_length_m: 6.621260718865305
      max_acc: 0.6000945731554046
      max_speed: 1.40911111824873
      min_clearance_m: 0.036900454510790305
      pce: 1.6703197514159962
      rce: 0.00040827831010532714
      sorr: 0.10731871452745419
      time_cost: 8.187043963156105
      total_cost: 9.965090707409662
  kinodynamic_astar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.942678032768902
      energy_kj: 3.2020093804983367
      frontend_cost: 76.80881712678692
      frontend_expanded_nodes: 11
      frontend_path_length_m: 6.621260718865305
      max_acc: 0.6354652031185857
      max_speed: 1.4490612324885193
      min_clearance_m: 0.04040372557500565
      pce: 1.7661853538690395
      rce: 0
      sorr: 0.8996861103581719
      time_cost: 7.942678032768902
      total_cost: 10.608549496996114
  kinodynamic_astar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.321995128151134
      energy_kj: 3.268601178916728
      frontend_cost: 74.21048002868777
      frontend_expanded_nodes: 34
      frontend_path_length_m: 6.6335069155543245
      max_acc: 0.5876211370987366
      max_speed: 1.3731234417754994
      min_clearance_m: 0.03607336818151262
      pce: 1.6618117261898242
      rce: 0
      sorr: 0
      time_cost: 8.321995128151134
      total_cost: 9.983806854340958
  kinodynamic_astar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.049163174189099
      energy_kj: 3.477893791899488
      frontend_cost: 88.73689322608831
      frontend_expanded_nodes: 8
      frontend_path_length_m: 6.479744047858192
      max_acc: 0.6134787394478255
      max_speed: 1.3666614257559098
      min_clearance_m: 0.03610990758873857
      pce: 2.297599761942387
      rce: 0
      sorr: 3.4712592471966377
      time_cost: 8.049163174189099
      total_cost: 13.818022183328123
  ompl_bitstar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.796771179159688
      energy_kj: 4.153598048762254
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 20006
      frontend_path_length_m: 6
      max_acc: 0.5112351498856887
      max_speed: 1.0003970152351318
      min_clearance_m: 0.019897692657163686
      pce: 0.9189025623469768
      rce: 0.00016111430324759816
      sorr: 1.6246263108285175
      time_cost: 8.796771179159688
      total_cost: 11.34046116663843
  ompl_bitstar/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.638315893080556
      energy_kj: 4.1388155656324725
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 20004
      frontend_path_length_m: 6
      max_acc: 0.5516430205472318
      max_speed: 1.0003371245475399
      min_clearance_m: 0.032117786824666414
      pce: 1.0866842946341095
      rce: 0
      sorr: 2.1659333868166546
      time_cost: 8.638315893080556
      total_cost: 11.89093357453132
  ompl_bitstar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL BITstar: Timeout"
    attempts: 0
  ompl_bitstar/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.577185327574934
      energy_kj: 4.27207663786044
      frontend_cost: 23.250286381707507
      frontend_expanded_nodes: 20021
      frontend_path_length_m: 6
      max_acc: 0.55417406342745
      max_speed: 1.000457000699556
      min_clearance_m: 0.03211331790795044
      pce: 1.1658342491092946
      rce: 0
      sorr: 3.698972581241095
      time_cost: 8.577185327574934
      total_cost: 13.441992157925323
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.44572585057205
      energy_kj: 6.86879977129879
      frontend_cost: 19.76569655378486
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 18.23402742661838
      max_acc: 0.6808789640425413
      max_speed: 1.4346510567403308
      min_clearance_m: 0.029798251560091443
      pce: 3.5208197054723556
      rce: 0.0016293802618930287
      sorr: 0.17820652480981455
      time_cost: 17.44572585057205
      total_cost: 21.146381461116114
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.544803554401291
      energy_kj: 5.463135026336888
      frontend_cost: 28.876672423210255
      frontend_expanded_nodes: 20001
      frontend_path_length_m: 16.452545331022062
      max_acc: 0.8071507430736272
      max_speed: 1.8962274309572613
      min_clearance_m: 0.036956555984136524
      pce: 3.049794180521866
      rce: 0
      sorr: 1.5342522478122866
      time_cost: 13.544803554401291
      total_cost: 18.128849982735446
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.47593044652085
      energy_kj: 6.471586439073263
      frontend_cost: 16.36834676865554
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 16.368346768655538
      max_acc: 0.703634814671269
      max_speed: 1.5038354390098747
      min_clearance_m: 0.03091136349790792
      pce: 3.338790562387147
      rce: 0
      sorr: 0
      time_cost: 16.47593044652085
      total_cost: 19.814721008907995
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.494608440190916
      energy_kj: 5.40373628932754
      frontend_cost: 62.85768716194183
      frontend_expanded_nodes: 20010
      frontend_path_length_m: 16.22113894311253
      max_acc: 0.8734380780550702
      max_speed: 1.9600013820378435
      min_clearance_m: 0.036229950701984245
      pce: 3.5582398824077672
      rce: 0
      sorr: 5.3883893455144
      time_cost: 12.494608440190916
      total_cost: 21.441237668113082
  ompl_bitstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.144496798532435
      energy_kj: 3.2082233599897263
      frontend_cost: 6.544080857378848
      frontend_expanded_nodes: 20003
      frontend_path_length_m: 6.375799322732063
      max_acc: 0.6056099459563654
      max_speed: 1.403154674152635
      min_clearance_m: 0.03862264052443543
      pce: 1.64926008876231
      rce: 0.00042138196360478773
      sorr: 0.10054341116938124
      time_cost: 8.144496798532435
      total_cost: 9.89472168042773
  ompl_bitstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 9.221820594089353
      energy_kj: 3.716172926974235
      frontend_cost: 11.42179611638774
      frontend_expanded_nodes: 20003
      frontend_path_length_m: 6.5075925466900495
      max_acc: 0.6025623399959774
      max_speed: 1.2077362273998662
      min_clearance_m: 0.04231584929334073
      pce: 2.0440724530880763
      rce: 0
      sorr: 1.0445776432693683
      time_cost: 9.221820594089353
      total_cost: 12.310470690446797
  ompl_bitstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.306232060949055
      energy_kj: 3.2624160953222012
      frontend_cost: 6.252267250014899
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 6.252267250014899
      max_acc: 0.5877400555187755
      max_speed: 1.3719934799969686
      min_clearance_m: 0.036614507363382134
      pce: 1.6569114676640513
      rce: 0
      sorr: 0
      time_cost: 8.306232060949055
      total_cost: 9.963143528613106
  ompl_bitstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.372874989633718
      energy_kj: 3.1866955636677514
      frontend_cost: 24.667953308385055
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 6.365845047427382
      max_acc: 0.721340838435211
      max_speed: 1.5545038322191458
      min_clearance_m: 0.041687676786710835
      pce: 2.1075818403489146
      rce: 0
      sorr: 3.1796051256927687
      time_cost: 7.372874989633718
      total_cost: 12.6600619556754
  ompl_fmt/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL FMT: Timeout"
    attempts: 0
  ompl_fmt/minco_shape_adaptive/grasp_transport/fixed:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL FMT: Timeout"
    attempts: 0
  ompl_fmt/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL FMT: Timeout"
    attempts: 0
  ompl_fmt/minco_shape_adaptive/grasp_transport/min_size:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL FMT: Timeout"
    attempts: 0
  ompl_fmt/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.653749769361427
      energy_kj: 5.417555537054647
      frontend_cost: 19.11255430525451
      frontend_expanded_nodes: 13736
      frontend_path_length_m: 17.063933633413697
      max_acc: 0.7758694529304924
      max_speed: 1.861728445040574
      min_clearance_m: 0.03074291010692807
      pce: 2.7806788789820325
      rce: 0.03421708016786011
      sorr: 0.5655910376954911
      time_cost: 13.653749769361427
      total_cost: 17.03423676620681
  ompl_fmt/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.526361384615566
      energy_kj: 5.455409155532858
      frontend_cost: 27.980974118373112
      frontend_expanded_nodes: 15358
      frontend_path_length_m: 15.942219304050692
      max_acc: 0.7932721620570877
      max_speed: 1.8783382745143522
      min_clearance_m: 0.0349940030620313
      pce: 2.9899051566649315
      rce: 0
      sorr: 1.5321632591951244
      time_cost: 13.526361384615566
      total_cost: 18.04842980047562
  ompl_fmt/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.258307950880594
      energy_kj: 5.993222975284142
      frontend_cost: 16.059736707554315
      frontend_expanded_nodes: 16488
      frontend_path_length_m: 16.05973670755431
      max_acc: 0.7117115023517071
      max_speed: 1.4981122302175038
      min_clearance_m: 0.027864966265486547
      pce: 3.0040957793822516
      rce: 0
      sorr: 0
      time_cost: 15.258307950880594
      total_cost: 18.262403730262847
  ompl_fmt/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.115350334797952
      energy_kj: 5.236257959419699
      frontend_cost: 58.111965402671174
      frontend_expanded_nodes: 14181
      frontend_path_length_m: 14.996451623909328
      max_acc: 0.7865591259472617
      max_speed: 2.0000394818234772
      min_clearance_m: 0.0412167853966742
      pce: 3.077131623516987
      rce: 0
      sorr: 5.22483157224918
      time_cost: 12.115350334797952
      total_cost: 20.41731353056412
  ompl_fmt/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.156531529300576
      energy_kj: 3.2117175894372996
      frontend_cost: 6.555280358710794
      frontend_expanded_nodes: 7755
      frontend_path_length_m: 6.34062064936469
      max_acc: 0.6047697027817153
      max_speed: 1.4009397466095488
      min_clearance_m: 0.03842939059803177
      pce: 1.6599075604994995
      rce: 0.00046531068417587234
      sorr: 0.08709404616565347
      time_cost: 8.156531529300576
      total_cost: 9.903998446649904
  ompl_fmt/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.912187286589259
      energy_kj: 3.1897534321119942
      frontend_cost: 11.056246479428832
      frontend_expanded_nodes: 8197
      frontend_path_length_m: 6.299319877210368
      max_acc: 0.6383965938394847
      max_speed: 1.4467455106814129
      min_clearance_m: 0.04091210292800687
      pce: 1.760891232726766
      rce: 0
      sorr: 0.8962323507168972
      time_cost: 7.912187286589259
      total_cost: 10.569310870032922
  ompl_fmt/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.319014900606074
      energy_kj: 3.26742705201317
      frontend_cost: 6.385029409125316
      frontend_expanded_nodes: 8489
      frontend_path_length_m: 6.385029409125315
      max_acc: 0.5860049892744505
      max_speed: 1.372174362588016
      min_clearance_m: 0.03606127752707028
      pce: 1.660843539494213
      rce: 0
      sorr: 0
      time_cost: 8.319014900606074
      total_cost: 9.979858440100287
  ompl_fmt/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.085142559942707
      energy_kj: 3.493395924489953
      frontend_cost: 24.31243132139758
      frontend_expanded_nodes: 7540
      frontend_path_length_m: 6.274098574893214
      max_acc: 0.6129200932102439
      max_speed: 1.3595369653824174
      min_clearance_m: 0.03802258105064269
      pce: 2.3453215424414164
      rce: 0
      sorr: 3.4867756148987508
      time_cost: 8.085142559942707
      total_cost: 13.917239717282873
  ompl_informed_rrtstar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL InformedRRTstar: Approximate solution"
    attempts: 0
  ompl_informed_rrtstar/minco_shape_adaptive/grasp_transport/fixed:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL InformedRRTstar: Approximate solution"
    attempts: 0
  ompl_informed_rrtstar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL InformedRRTstar: Approximate solution"
    attempts: 0
  ompl_informed_rrtstar/minco_shape_adaptive/grasp_transport/min_size:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL InformedRRTstar: Approximate solution"
    attempts: 0
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.457544955487494
      energy_kj: 6.120368893634618
      frontend_cost: 16.654427071420695
      frontend_expanded_nodes: 60282
      frontend_path_length_m: 16.337398199551778
      max_acc: 0.7819840267460494
      max_speed: 1.721068355410041
      min_clearance_m: 0.03355248860996248
      pce: 3.183014676174955
      rce: 0.018877286851929874
      sorr: 0.5209794640058248
      time_cost: 15.457544955487494
      total_cost: 19.180416382520203
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.30134433282413
      energy_kj: 6.169441220016153
      frontend_cost: 29.030343406130307
      frontend_expanded_nodes: 60084
      frontend_path_length_m: 16.54009971794802
      max_acc: 0.7981493513179957
      max_speed: 1.7562839942731725
      min_clearance_m: 0.03748053391915273
      pce: 3.3322266651749137
      rce: 0
      sorr: 1.7332198169503397
      time_cost: 15.30134433282413
      total_cost: 20.366790814949383
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.469709358208938
      energy_kj: 6.469249035704301
      frontend_cost: 17.10128097146776
      frontend_expanded_nodes: 60310
      frontend_path_length_m: 17.10128097146776
      max_acc: 0.6823844391638922
      max_speed: 1.5161479369849118
      min_clearance_m: 0.0320259371617035
      pce: 3.310465271035468
      rce: 0
      sorr: 0
      time_cost: 16.469709358208938
      total_cost: 19.780174629244407
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.410288936690794
      energy_kj: 5.365533399449464
      frontend_cost: 59.0965649672469
      frontend_expanded_nodes: 60071
      frontend_path_length_m: 15.25053871749778
      max_acc: 0.7999072453330126
      max_speed: 1.8764489280930463
      min_clearance_m: 0.0350295210456067
      pce: 3.5424855852589245
      rce: 0
      sorr: 5.352025955940906
      time_cost: 12.410288936690794
      total_cost: 21.304800477890623
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.150156622426517
      energy_kj: 3.2092811912426624
      frontend_cost: 6.334832689710677
      frontend_expanded_nodes: 60025
      frontend_path_length_m: 6.317268748307022
      max_acc: 0.6072811451264536
      max_speed: 1.4028981037517232
      min_clearance_m: 0.038865200080620506
      pce: 1.6627400540371653
      rce: 0.00036156091910448016
      sorr: 0.08757906886087094
      time_cost: 8.150156622426517
      total_cost: 9.900837306243657
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.89713142025728
      energy_kj: 3.1836910636760027
      frontend_cost: 11.007963390601091
      frontend_expanded_nodes: 60023
      frontend_path_length_m: 6.2718104599016105
      max_acc: 0.6399554991813138
      max_speed: 1.4480345321496468
      min_clearance_m: 0.04139974810104331
      pce: 1.756243185229156
      rce: 0
      sorr: 0.8945269367793635
      time_cost: 7.89713142025728
      total_cost: 10.5479015422658
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.30179285923105
      energy_kj: 3.260682851378712
      frontend_cost: 6.259106971244089
      frontend_expanded_nodes: 60136
      frontend_path_length_m: 6.25910697124409
      max_acc: 0.5895892025147925
      max_speed: 1.3743279059449904
      min_clearance_m: 0.036521720261493924
      pce: 1.657156226694421
      rce: 0
      sorr: 0
      time_cost: 8.30179285923105
      total_cost: 9.958949085925472
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.36265178645904
      energy_kj: 3.1822907109585494
      frontend_cost: 24.25863476441164
      frontend_expanded_nodes: 60036
      frontend_path_length_m: 6.2602157780063585
      max_acc: 0.7211254374958075
      max_speed: 1.5526708292242675
      min_clearance_m: 0.044528906376770816
      pce: 2.1078106067967934
      rce: 0
      sorr: 3.175196296130359
      time_cost: 7.36265178645904
      total_cost: 12.645658689386192
  ompl_lazyprmstar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.796771179159688
      energy_kj: 4.153598048762254
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 2161
      frontend_path_length_m: 6
      max_acc: 0.5112351498856887
      max_speed: 1.0003970152351318
      min_clearance_m: 0.019897692657163686
      pce: 0.9189025623469768
      rce: 0.00016111430324759816
      sorr: 1.6246263108285175
      time_cost: 8.796771179159688
      total_cost: 11.34046116663843
  ompl_lazyprmstar/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.638315893080556
      energy_kj: 4.1388155656324725
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 36
      frontend_path_length_m: 6
      max_acc: 0.5516430205472318
      max_speed: 1.0003371245475399
      min_clearance_m: 0.032117786824666414
      pce: 1.0866842946341095
      rce: 0
      sorr: 2.1659333868166546
      time_cost: 8.638315893080556
      total_cost: 11.89093357453132
  ompl_lazyprmstar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL LazyPRMstar: Timeout"
    attempts: 0
  ompl_lazyprmstar/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.577185327574934
      energy_kj: 4.27207663786044
      frontend_cost: 23.250286381707507
      frontend_expanded_nodes: 36
      frontend_path_length_m: 6
      max_acc: 0.55417406342745
      max_speed: 1.000457000699556
      min_clearance_m: 0.03211331790795044
      pce: 1.1658342491092946
      rce: 0
      sorr: 3.698972581241095
      time_cost: 8.577185327574934
      total_cost: 13.441992157925323
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 18.032749652750226
      energy_kj: 7.096647708975606
      frontend_cost: 22.65310846506025
      frontend_expanded_nodes: 3788
      frontend_path_length_m: 19.65068688641353
      max_acc: 0.8468482721673584
      max_speed: 1.521899398032693
      min_clearance_m: 0.037355538397451885
      pce: 3.6189903832506567
      rce: 0.003840971024877418
      sorr: 0.10788819110225016
      time_cost: 18.032749652750226
      total_cost: 21.76346919812801
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.221280030312077
      energy_kj: 6.137308156247797
      frontend_cost: 29.067002027868643
      frontend_expanded_nodes: 4269
      frontend_path_length_m: 16.560986051353353
      max_acc: 0.7779887875717653
      max_speed: 1.7330934487605263
      min_clearance_m: 0.030375793853690956
      pce: 3.3853982726630365
      rce: 0
      sorr: 1.7241507421861142
      time_cost: 15.221280030312077
      total_cost: 20.330829045161227
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.453213965705913
      energy_kj: 6.462850826218598
      frontend_cost: 16.556324559559908
      frontend_expanded_nodes: 4622
      frontend_path_length_m: 16.55632455955991
      max_acc: 0.689028767523593
      max_speed: 1.5261098345347508
      min_clearance_m: 0.029605764717612865
      pce: 3.3267030571992895
      rce: 0
      sorr: 0
      time_cost: 16.453213965705913
      total_cost: 19.779917022905202
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.412927199151287
      energy_kj: 5.366615249415236
      frontend_cost: 64.33908289106134
      frontend_expanded_nodes: 4460
      frontend_path_length_m: 16.60342993864544
      max_acc: 0.8052915061995093
      max_speed: 1.8913477410875672
      min_clearance_m: 0.04279058514086913
      pce: 3.5218585042417287
      rce: 0
      sorr: 5.35316372551648
      time_cost: 12.412927199151287
      total_cost: 21.287949428909496
  ompl_lazyprmstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.162722568968366
      energy_kj: 3.214994799834235
      frontend_cost: 7.066928508366311
      frontend_expanded_nodes: 1001
      frontend_path_length_m: 6.8079561656820164
      max_acc: 0.6062298465632885
      max_speed: 1.4062615168575932
      min_clearance_m: 0.03919716786964976
      pce: 1.6696659072183466
      rce: 0.0003312284028699572
      sorr: 0.09626371994208315
      time_cost: 8.162722568968366
      total_cost: 9.928983424531665
  ompl_lazyprmstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.904261778309568
      energy_kj: 3.186562183620402
      frontend_cost: 11.391086437543436
      frontend_expanded_nodes: 960
      frontend_path_length_m: 6.490095615470588
      max_acc: 0.6381457923171197
      max_speed: 1.4479473754156664
      min_clearance_m: 0.04085690258612071
      pce: 1.7579004519698822
      rce: 0
      sorr: 0.8953346094654933
      time_cost: 7.904261778309568
      total_cost: 10.557496839744942
  ompl_lazyprmstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.314804886118154
      energy_kj: 3.2657917019071183
      frontend_cost: 6.520795273250459
      frontend_expanded_nodes: 947
      frontend_path_length_m: 6.52079527325046
      max_acc: 0.5900112358947127
      max_speed: 1.3724504715938868
      min_clearance_m: 0.03720398335615234
      pce: 1.6558310242893488
      rce: 0
      sorr: 0
      time_cost: 8.314804886118154
      total_cost: 9.970635910407502
  ompl_lazyprmstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.3746781214633845
      energy_kj: 3.1874670644143492
      frontend_cost: 25.331005073284228
      frontend_expanded_nodes: 792
      frontend_path_length_m: 6.536953086057388
      max_acc: 0.7214868456542609
      max_speed: 1.5526645657039724
      min_clearance_m: 0.043788829459013315
      pce: 2.1092976369450254
      rce: 0
      sorr: 3.180382739203647
      time_cost: 7.3746781214633845
      total_cost: 12.664358497612056
  ompl_prmstar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.796771179159688
      energy_kj: 4.153598048762254
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 20020
      frontend_path_length_m: 6
      max_acc: 0.5112351498856887
      max_speed: 1.0003970152351318
      min_clearance_m: 0.019897692657163686
      pce: 0.9189025623469768
      rce: 0.00016111430324759816
      sorr: 1.6246263108285175
      time_cost: 8.796771179159688
      total_cost: 11.34046116663843
  ompl_prmstar/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.638315893080556
      energy_kj: 4.1388155656324725
      frontend_cost: 16.02942431661463
      frontend_expanded_nodes: 20040
      frontend_path_length_m: 6
      max_acc: 0.5516430205472318
      max_speed: 1.0003371245475399
      min_clearance_m: 0.032117786824666414
      pce: 1.0866842946341095
      rce: 0
      sorr: 2.1659333868166546
      time_cost: 8.638315893080556
      total_cost: 11.89093357453132
  ompl_prmstar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL PRMstar: Timeout"
    attempts: 0
  ompl_prmstar/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.577185327574934
      energy_kj: 4.27207663786044
      frontend_cost: 23.250286381707507
      frontend_expanded_nodes: 20056
      frontend_path_length_m: 6
      max_acc: 0.55417406342745
      max_speed: 1.000457000699556
      min_clearance_m: 0.03211331790795044
      pce: 1.1658342491092946
      rce: 0
      sorr: 3.698972581241095
      time_cost: 8.577185327574934
      total_cost: 13.441992157925323
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 18.241935525705575
      energy_kj: 7.182928926637387
      frontend_cost: 23.946917962361074
      frontend_expanded_nodes: 20260
      frontend_path_length_m: 17.854100650010963
      max_acc: 0.6965178414081106
      max_speed: 1.4201256245373415
      min_clearance_m: 0.034172368594896696
      pce: 3.7231501264580356
      rce: 0.0015696882051861039
      sorr: 0.19870600333745733
      time_cost: 18.241935525705575
      total_cost: 22.165361343706255
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 14.299802733105683
      energy_kj: 5.769210394426903
      frontend_cost: 30.369108508646473
      frontend_expanded_nodes: 20207
      frontend_path_length_m: 17.302863972826966
      max_acc: 0.8337520795977355
      max_speed: 2.0000153305540107
      min_clearance_m: 0.03277412137997796
      pce: 3.129844177512743
      rce: 0
      sorr: 1.6197728079567055
      time_cost: 14.299802733105683
      total_cost: 19.04941971857513
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.43363042344308
      energy_kj: 6.847950911324602
      frontend_cost: 17.095557326047047
      frontend_expanded_nodes: 20019
      frontend_path_length_m: 17.095557326047043
      max_acc: 0.729199948032257
      max_speed: 1.4656828526719716
      min_clearance_m: 0.03453817293576013
      pce: 3.4704320039590337
      rce: 0
      sorr: 0
      time_cost: 17.43363042344308
      total_cost: 20.904062427402113
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.502099613395721
      energy_kj: 5.406962922022279
      frontend_cost: 62.299561315379535
      frontend_expanded_nodes: 20089
      frontend_path_length_m: 16.077108235593453
      max_acc: 0.8614681706607139
      max_speed: 1.9617154886445287
      min_clearance_m: 0.03540869974174948
      pce: 3.5423529919681713
      rce: 0
      sorr: 5.391619967592772
      time_cost: 12.502099613395721
      total_cost: 21.436072572956665
  ompl_prmstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.213302903277757
      energy_kj: 3.2319851490932785
      frontend_cost: 8.388173604380995
      frontend_expanded_nodes: 20032
      frontend_path_length_m: 6.7686305889598435
      max_acc: 0.5983274145839509
      max_speed: 1.39256594732691
      min_clearance_m: 0.037675185463057585
      pce: 1.6347260316592704
      rce: 0.00042105101658687194
      sorr: 0.06574451613464101
      time_cost: 8.213302903277757
      total_cost: 9.914194502088256
  ompl_prmstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.928400913941264
      energy_kj: 3.196272217856903
      frontend_cost: 12.059271842147888
      frontend_expanded_nodes: 20051
      frontend_path_length_m: 6.870795695377162
      max_acc: 0.6371551404674681
      max_speed: 1.4499986152323459
      min_clearance_m: 0.0404505966513227
      pce: 1.7633105672016576
      rce: 0
      sorr: 0.8980689070103555
      time_cost: 7.928400913941264
      total_cost: 10.589780388153276
  ompl_prmstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.339332937442837
      energy_kj: 3.275430649989142
      frontend_cost: 6.739321827643225
      frontend_expanded_nodes: 20086
      frontend_path_length_m: 6.739321827643226
      max_acc: 0.5859804919770036
      max_speed: 1.3806137151492857
      min_clearance_m: 0.0360910925739156
      pce: 1.6649173469830252
      rce: 0
      sorr: 0
      time_cost: 8.339332937442837
      total_cost: 10.004250284425861
  ompl_prmstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.366132471086542
      energy_kj: 3.183785270750241
      frontend_cost: 25.53550275478795
      frontend_expanded_nodes: 20030
      frontend_path_length_m: 6.589726041921753
      max_acc: 0.7198779308311047
      max_speed: 1.5515969767113218
      min_clearance_m: 0.044833225322492516
      pce: 2.104849561567133
      rce: 0
      sorr: 3.1766973662957834
      time_cost: 7.366132471086542
      total_cost: 12.647679398949457
  ompl_rrtconnect/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTConnect: Approximate solution"
    attempts: 0
  ompl_rrtconnect/minco_shape_adaptive/grasp_transport/fixed:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTConnect: Approximate solution"
    attempts: 0
  ompl_rrtconnect/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL RRTConnect: Approximate solution"
    attempts: 0
  ompl_rrtconnect/minco_shape_adaptive/grasp_transport/min_size:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTConnect: Approximate solution"
    attempts: 0
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 2
    metrics:
      duration_s: 18.66540892993501
      energy_kj: 7.421043694035928
      frontend_cost: 38.056127544471295
      frontend_expanded_nodes: 2179
      frontend_path_length_m: 19.845669815171174
      max_acc: 0.8347395978743148
      max_speed: 1.7393430491129824
      min_clearance_m: 0.10229149063056736
      pce: 4.130910417753979
      rce: 0.02411336769530609
      sorr: 0.9572646140766846
      time_cost: 18.66540892993501
      total_cost: 23.777697329460977
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.556057416608972
      energy_kj: 7.081354695406768
      frontend_cost: 36.47336336403097
      frontend_expanded_nodes: 2100
      frontend_path_length_m: 20.780775992792528
      max_acc: 0.8792727952599344
      max_speed: 1.5833333618658225
      min_clearance_m: 0.0437878177506405
      pce: 3.8866312646368244
      rce: 0
      sorr: 1.9886165529067348
      time_cost: 17.556057416608972
      total_cost: 23.431305234152532
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.792392887413264
      energy_kj: 6.992971303806241
      frontend_cost: 20.131374542709906
      frontend_expanded_nodes: 2940
      frontend_path_length_m: 20.131374542709906
      max_acc: 0.8426344524290308
      max_speed: 1.5540494876432507
      min_clearance_m: 0.0427125146669549
      pce: 3.5974541782897886
      rce: 0
      sorr: 0
      time_cost: 17.792392887413264
      total_cost: 21.38984706570305
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.36343669868864
      energy_kj: 5.775253505651306
      frontend_cost: 62.62186731000175
      frontend_expanded_nodes: 1044
      frontend_path_length_m: 16.160282855500075
      max_acc: 0.7949124437595196
      max_speed: 2.000023972778156
      min_clearance_m: 0.03986128723566208
      pce: 3.356498990312853
      rce: 0
      sorr: 5.763077752405265
      time_cost: 13.36343669868864
      total_cost: 22.483013441406758
  ompl_rrtconnect/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.51263654101286
      energy_kj: 3.3460581404968006
      frontend_cost: 9.663928555103798
      frontend_expanded_nodes: 286
      frontend_path_length_m: 7.032221386996822
      max_acc: 0.6307223624458905
      max_speed: 1.4065470054652478
      min_clearance_m: 0.0407809185054696
      pce: 1.7229691582251203
      rce: 0.0013712845940469973
      sorr: 0.014562468190431246
      time_cost: 8.51263654101286
      total_cost: 10.251539452022458
  ompl_rrtconnect/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.330731337051354
      energy_kj: 3.359449901344424
      frontend_cost: 12.100181073664949
      frontend_expanded_nodes: 298
      frontend_path_length_m: 6.894103794313819
      max_acc: 0.6515850286741496
      max_speed: 1.430503097212813
      min_clearance_m: 0.04173815880663296
      pce: 1.8521001403968897
      rce: 0
      sorr: 0.9436418349263177
      time_cost: 8.330731337051354
      total_cost: 11.12647331237456
  ompl_rrtconnect/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 9.060423753693643
      energy_kj: 3.559993289815582
      frontend_cost: 8.195504682192396
      frontend_expanded_nodes: 302
      frontend_path_length_m: 8.195504682192393
      max_acc: 0.7068701415882531
      max_speed: 1.4896720657935136
      min_clearance_m: 0.03475545185140084
      pce: 1.8067080172477568
      rce: 0
      sorr: 0
      time_cost: 9.060423753693643
      total_cost: 10.8671317709414
  ompl_rrtconnect/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.546254205704495
      energy_kj: 3.692874291236497
      frontend_cost: 26.93583632184422
      frontend_expanded_nodes: 182
      frontend_path_length_m: 6.9510979696786945
      max_acc: 0.6814564190059581
      max_speed: 1.264318072495139
      min_clearance_m: 0.03707287393573324
      pce: 2.4402275620416436
      rce: 0
      sorr: 3.6856333134814796
      time_cost: 8.546254205704495
      total_cost: 14.672115081227618
  ompl_rrtstar/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTstar: Approximate solution"
    attempts: 0
  ompl_rrtstar/minco_shape_adaptive/grasp_transport/fixed:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTstar: Approximate solution"
    attempts: 0
  ompl_rrtstar/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL RRTstar: Approximate solution"
    attempts: 0
  ompl_rrtstar/minco_shape_adaptive/grasp_transport/min_size:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL RRTstar: Approximate solution"
    attempts: 0
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.457544955487494
      energy_kj: 6.120368893634618
      frontend_cost: 16.654427071420695
      frontend_expanded_nodes: 60107
      frontend_path_length_m: 16.337398199551778
      max_acc: 0.7819840267460494
      max_speed: 1.721068355410041
      min_clearance_m: 0.03355248860996248
      pce: 3.183014676174955
      rce: 0.018877286851929874
      sorr: 0.5209794640058248
      time_cost: 15.457544955487494
      total_cost: 19.180416382520203
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.30134433282413
      energy_kj: 6.169441220016153
      frontend_cost: 29.030343406130307
      frontend_expanded_nodes: 60084
      frontend_path_length_m: 16.54009971794802
      max_acc: 0.7981493513179957
      max_speed: 1.7562839942731725
      min_clearance_m: 0.03748053391915273
      pce: 3.3322266651749137
      rce: 0
      sorr: 1.7332198169503397
      time_cost: 15.30134433282413
      total_cost: 20.366790814949383
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.469709358208938
      energy_kj: 6.469249035704301
      frontend_cost: 17.10128097146776
      frontend_expanded_nodes: 60310
      frontend_path_length_m: 17.10128097146776
      max_acc: 0.6823844391638922
      max_speed: 1.5161479369849118
      min_clearance_m: 0.0320259371617035
      pce: 3.310465271035468
      rce: 0
      sorr: 0
      time_cost: 16.469709358208938
      total_cost: 19.780174629244407
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.410288936690794
      energy_kj: 5.365533399449464
      frontend_cost: 59.0965649672469
      frontend_expanded_nodes: 60071
      frontend_path_length_m: 15.25053871749778
      max_acc: 0.7999072453330126
      max_speed: 1.8764489280930463
      min_clearance_m: 0.0350295210456067
      pce: 3.5424855852589245
      rce: 0
      sorr: 5.352025955940906
      time_cost: 12.410288936690794
      total_cost: 21.304800477890623
  ompl_rrtstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.151300267879492
      energy_kj: 3.2101402957233707
      frontend_cost: 6.393699110650416
      frontend_expanded_nodes: 60027
      frontend_path_length_m: 6.392561436408338
      max_acc: 0.607731701367286
      max_speed: 1.4063052573174648
      min_clearance_m: 0.039289993118889914
      pce: 1.6616024470634325
      rce: 0.00036104032348665237
      sorr: 0.09206147577464548
      time_cost: 8.151300267879492
      total_cost: 9.905325231041056
  ompl_rrtstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.89713142025728
      energy_kj: 3.1836910636760027
      frontend_cost: 11.007963390601091
      frontend_expanded_nodes: 60006
      frontend_path_length_m: 6.2718104599016105
      max_acc: 0.6399554991813138
      max_speed: 1.4480345321496468
      min_clearance_m: 0.04139974810104331
      pce: 1.756243185229156
      rce: 0
      sorr: 0.8945269367793635
      time_cost: 7.89713142025728
      total_cost: 10.5479015422658
  ompl_rrtstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.31607983012037
      energy_kj: 3.266284927000521
      frontend_cost: 6.29893573130076
      frontend_expanded_nodes: 60090
      frontend_path_length_m: 6.29893573130076
      max_acc: 0.5891747743254596
      max_speed: 1.3707495693433194
      min_clearance_m: 0.04024418787794048
      pce: 1.6591377582075206
      rce: 0
      sorr: 0
      time_cost: 8.31607983012037
      total_cost: 9.975217588327892
  ompl_rrtstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.36265178645904
      energy_kj: 3.1822907109585494
      frontend_cost: 24.25863476441164
      frontend_expanded_nodes: 60090
      frontend_path_length_m: 6.2602157780063585
      max_acc: 0.7211254374958075
      max_speed: 1.5526708292242675
      min_clearance_m: 0.044528906376770816
      pce: 2.1078106067967934
      rce: 0
      sorr: 3.175196296130359
      time_cost: 7.36265178645904
      total_cost: 12.645658689386192
  ompl_sst/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 10.480445648246848
      energy_kj: 5.022751699631939
      frontend_cost: 276.88650565346876
      frontend_expanded_nodes: 100005
      frontend_path_length_m: 13.994610483353862
      max_acc: 0.6009062269290281
      max_speed: 1.000156116285713
      min_clearance_m: 0.0112857259903776
      pce: 2.0367292034206215
      rce: 0
      sorr: 2.627820910837295
      time_cost: 10.480445648246848
      total_cost: 15.144995762504765
  ompl_sst/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.561780340706912
      energy_kj: 4.264396109076338
      frontend_cost: 248.84472821368803
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 11.862646426703947
      max_acc: 0.5602714923797528
      max_speed: 1.0001763810329622
      min_clearance_m: 0.022241077727774845
      pce: 1.2062798270068755
      rce: 0
      sorr: 3.6923290703615574
      time_cost: 8.561780340706912
      total_cost: 13.460389238075345
  ompl_sst/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: no_path
    reason: SST draws radius accelerations at random (docs/FRONTENDS.md), so in adaptive mode its tree does not get through the two walls of the 16 m corridor (a 0.40 m gap at a small radius or the open end) within 100,000 state checks; in the fixed-radius modes, with the radius pinned, it does
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 19.83359600385856
      energy_kj: 7.996343324744063
      frontend_cost: 501.9171246913752
      frontend_expanded_nodes: 100000
      frontend_path_length_m: 38.63101553887076
      max_acc: 0.7183597309191609
      max_speed: 1.3308469564285321
      min_clearance_m: 0.043844469667064886
      pce: 4.534764636696914
      rce: 0
      sorr: 2.2465987881552913
      time_cost: 19.83359600385856
      total_cost: 26.614959428710765
  ompl_sst/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 19.867489703945832
      energy_kj: 7.806622550428437
      frontend_cost: 446.5825753702512
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 34.05906343370158
      max_acc: 0.8430935839422768
      max_speed: 1.626643362500323
      min_clearance_m: 0.03908291613269744
      pce: 3.985164114141351
      rce: 0
      sorr: 0
      time_cost: 19.867489703945832
      total_cost: 23.852653818087184
  ompl_sst/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.690954066593445
      energy_kj: 7.645548688929938
      frontend_cost: 364.91495758330524
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 29.256125958927818
      max_acc: 0.7794101377235179
      max_speed: 1.3759767100200249
      min_clearance_m: 0.042709869033234225
      pce: 5.125270840585813
      rce: 0
      sorr: 7.629350600358678
      time_cost: 17.690954066593445
      total_cost: 30.445575507537935
  ompl_sst/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.517506060879182
      energy_kj: 3.3474446517815566
      frontend_cost: 187.36404345410244
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 14.437252071978689
      max_acc: 0.6296608266280986
      max_speed: 1.399950187234619
      min_clearance_m: 0.03992913169782396
      pce: 1.7094589949609151
      rce: 0.006055212397707832
      sorr: 0.009318272158342786
      time_cost: 8.517506060879182
      total_cost: 10.242338540396148
  ompl_sst/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.889964276340507
      energy_kj: 3.180748341726988
      frontend_cost: 145.51474825939505
      frontend_expanded_nodes: 100002
      frontend_path_length_m: 8.865996899974053
      max_acc: 0.6367265357183202
      max_speed: 1.4398889597819202
      min_clearance_m: 0.040127496074985614
      pce: 1.7512037375633054
      rce: 0
      sorr: 0.8937150972705288
      time_cost: 7.889964276340507
      total_cost: 10.534883111174342
  ompl_sst/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.28307488874758
      energy_kj: 3.2533448785678662
      frontend_cost: 118.06106419286337
      frontend_expanded_nodes: 100003
      frontend_path_length_m: 8.026245872800084
      max_acc: 0.5904232162841375
      max_speed: 1.3703244321430081
      min_clearance_m: 0.03720259440681271
      pce: 1.6541306872965047
      rce: 0
      sorr: 0
      time_cost: 8.28307488874758
      total_cost: 9.937205576044084
  ompl_sst/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.038717596198225
      energy_kj: 3.473317246042555
      frontend_cost: 137.33479143993418
      frontend_expanded_nodes: 100005
      frontend_path_length_m: 8.331334287102942
      max_acc: 0.6175959468342394
      max_speed: 1.354806488726518
      min_clearance_m: 0.040440547480091564
      pce: 2.2793583360492944
      rce: 0
      sorr: 3.4667545169021703
      time_cost: 8.038717596198225
      total_cost: 13.78483044914969
