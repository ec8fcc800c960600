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
      duration_s: 10.97326942348582
      energy_kj: 4.364825231042886
      frontend_cost: 129.43839950712533
      frontend_expanded_nodes: 54
      frontend_path_length_m: 14.269041790595905
      max_acc: 0.7363321069413665
      max_speed: 2.000056344495784
      min_clearance_m: 0.03967942308455543
      pce: 1.350739528129357
      rce: 0.1887125674215634
      sorr: 0.594795714338599
      time_cost: 10.97326942348582
      total_cost: 13.10751723337534
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.261066585103633
      energy_kj: 6.153345806787556
      frontend_cost: 175.22173167963246
      frontend_expanded_nodes: 1830
      frontend_path_length_m: 16.1218483326832
      max_acc: 0.695648339063002
      max_speed: 1.7572492892695346
      min_clearance_m: 0.032786734770977446
      pce: 3.3699261233199245
      rce: 0
      sorr: 1.7286574602698852
      time_cost: 15.261066585103633
      total_cost: 20.35965016869344
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 18.76937998450067
      energy_kj: 7.373238465915881
      frontend_cost: 161.7109104054412
      frontend_expanded_nodes: 343
      frontend_path_length_m: 16.61230148827538
      max_acc: 0.7305706607775722
      max_speed: 1.6081030892585986
      min_clearance_m: 0.037018633302238244
      pce: 3.6815434399760054
      rce: 0
      sorr: 0
      time_cost: 18.76937998450067
      total_cost: 22.450923424476677
  kinodynamic_astar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.753660758096585
      energy_kj: 5.946182402661018
      frontend_cost: 177.21561211650328
      frontend_expanded_nodes: 507
      frontend_path_length_m: 15.73400390043219
      max_acc: 0.8591062416056575
      max_speed: 1.8891794512576883
      min_clearance_m: 0.03919619220105923
      pce: 3.8995595921051436
      rce: 0
      sorr: 5.931364671850512
      time_cost: 13.753660758096585
      total_cost: 23.584585022052238
  kinodynamic_astar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.16193508467369
      energy_kj: 3.2157350474263278
      frontend_cost: 73.24940274224384
      frontend_expanded_nodes: 17
      frontend_path_length_m: 6.621260718865305
      max_acc: 0.6045905923602539
      max_speed: 1.4122841399148838
      min_clearance_m: 0.02671939390369985
      pce: 1.667200997306518
      rce: 0.0003830556202364364
      sorr: 0.10780273984643322
      time_cost: 8.16193508467369
      total_cost: 9.937321877446877
  kinodynamic_astar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.945322059315104
      energy_kj: 3.2030836276118566
      frontend_cost: 76.80881712678692
      frontend_expanded_nodes: 11
      frontend_path_length_m: 6.621260718865305
      max_acc: 0.6362303513198461
      max_speed: 1.4512646768009119
      min_clearance_m: 0.04152413635388447
      pce: 1.7643698212594807
      rce: 0
      sorr: 0.8999856055597196
      time_cost: 7.945322059315104
      total_cost: 10.609677486134304
  kinodynamic_astar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.325720147520087
      energy_kj: 3.2700547570512755
      frontend_cost: 74.21048002868777
      frontend_expanded_nodes: 34
      frontend_path_length_m: 6.6335069155543245
      max_acc: 0.5860343436870155
      max_speed: 1.3723899877125951
      min_clearance_m: 0.03621771358767116
      pce: 1.6649147591715778
      rce: 0
      sorr: 0
      time_cost: 8.325720147520087
      total_cost: 9.990634906691666
  kinodynamic_astar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.047665801829002
      energy_kj: 3.4772188982860905
      frontend_cost: 88.73689322608831
      frontend_expanded_nodes: 8
      frontend_path_length_m: 6.479744047858192
      max_acc: 0.6180819096735026
      max_speed: 1.3564879326151125
      min_clearance_m: 0.04017226650723008
      pce: 2.29689554292168
      rce: 0
      sorr: 3.470613494645696
      time_cost: 8.047665801829002
      total_cost: 13.815174839396377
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
      duration_s: 17.404306290414972
      energy_kj: 6.854796972681752
      frontend_cost: 19.76569655378486
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 18.23402742661838
      max_acc: 0.6819833128277908
      max_speed: 1.4399335098837436
      min_clearance_m: 0.029307423769621053
      pce: 3.556033259024448
      rce: 0.001538373974686142
      sorr: 0.20244002047988782
      time_cost: 17.404306290414972
      total_cost: 21.164317943893995
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.604160722903064
      energy_kj: 5.4868323866207245
      frontend_cost: 28.876672423210255
      frontend_expanded_nodes: 20001
      frontend_path_length_m: 16.452545331022062
      max_acc: 0.8094418358985517
      max_speed: 1.874352804209144
      min_clearance_m: 0.03805221123995649
      pce: 2.991100978543753
      rce: 0
      sorr: 1.5409757760519749
      time_cost: 13.604160722903064
      total_cost: 18.136237477498792
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.482511944355355
      energy_kj: 6.474115789083712
      frontend_cost: 16.36834676865554
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 16.368346768655538
      max_acc: 0.6986312886099288
      max_speed: 1.5060001654996047
      min_clearance_m: 0.031992896338644994
      pce: 3.2993619483775496
      rce: 0
      sorr: 0
      time_cost: 16.482511944355355
      total_cost: 19.781873892732904
  ompl_bitstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.528417641281766
      energy_kj: 5.418350894590848
      frontend_cost: 62.85768716194183
      frontend_expanded_nodes: 20010
      frontend_path_length_m: 16.22113894311253
      max_acc: 0.8519382327047847
      max_speed: 1.9403474619311805
      min_clearance_m: 0.036148210212016994
      pce: 3.568174321382994
      rce: 0
      sorr: 5.402969805544542
      time_cost: 12.528417641281766
      total_cost: 21.499561768209304
  ompl_bitstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.147918288578495
      energy_kj: 3.209031047817694
      frontend_cost: 6.544080857378848
      frontend_expanded_nodes: 20003
      frontend_path_length_m: 6.375799322732063
      max_acc: 0.6053649727148367
      max_speed: 1.4022118043194436
      min_clearance_m: 0.038804606429814224
      pce: 1.6512879854985203
      rce: 0.00041531965488035127
      sorr: 0.09467675782653012
      time_cost: 8.147918288578495
      total_cost: 9.894298351558426
  ompl_bitstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 9.189594894411405
      energy_kj: 3.7032239542880694
      frontend_cost: 11.42179611638774
      frontend_expanded_nodes: 20003
      frontend_path_length_m: 6.5075925466900495
      max_acc: 0.602123905113626
      max_speed: 1.2066514448193386
      min_clearance_m: 0.04431428939936916
      pce: 2.0361563675381795
      rce: 0
      sorr: 1.0409273613018315
      time_cost: 9.189594894411405
      total_cost: 12.266678623251416
  ompl_bitstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.3069627168166
      energy_kj: 3.2626984665278
      frontend_cost: 6.252267250014899
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 6.252267250014899
      max_acc: 0.5876026468229503
      max_speed: 1.3711752751547284
      min_clearance_m: 0.0365645482135917
      pce: 1.6561693435886888
      rce: 0
      sorr: 0
      time_cost: 8.3069627168166
      total_cost: 9.963132060405288
  ompl_bitstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.370301956219549
      energy_kj: 3.185572326230157
      frontend_cost: 24.667953308385055
      frontend_expanded_nodes: 20000
      frontend_path_length_m: 6.365845047427382
      max_acc: 0.7234117948129642
      max_speed: 1.552680585277258
      min_clearance_m: 0.03945482877997166
      pce: 2.1080955587830563
      rce: 0
      sorr: 3.178495486611038
      time_cost: 7.370301956219549
      total_cost: 12.656893001613643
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
      duration_s: 13.633680113350461
      energy_kj: 5.406140441093665
      frontend_cost: 19.11255430525451
      frontend_expanded_nodes: 13736
      frontend_path_length_m: 17.063933633413697
      max_acc: 0.7816731825236559
      max_speed: 1.853624236044245
      min_clearance_m: 0.031148099062316872
      pce: 2.793596799476943
      rce: 0.03931280288839719
      sorr: 0.5262983430518392
      time_cost: 13.633680113350461
      total_cost: 16.99288805876764
  ompl_fmt/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.58264171468084
      energy_kj: 5.477958021494469
      frontend_cost: 27.980974118373112
      frontend_expanded_nodes: 15358
      frontend_path_length_m: 15.942219304050692
      max_acc: 0.7973143271136874
      max_speed: 1.8766599623722637
      min_clearance_m: 0.037173086726156955
      pce: 2.9779964663130847
      rce: 0
      sorr: 1.5385382665962555
      time_cost: 13.58264171468084
      total_cost: 18.09917644759018
  ompl_fmt/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.223647104327515
      energy_kj: 5.979632975707816
      frontend_cost: 16.059736707554315
      frontend_expanded_nodes: 16488
      frontend_path_length_m: 16.05973670755431
      max_acc: 0.712150058545852
      max_speed: 1.523423004775549
      min_clearance_m: 0.02860784531424087
      pce: 3.0174004407393027
      rce: 0
      sorr: 0
      time_cost: 15.223647104327515
      total_cost: 18.241047545066817
  ompl_fmt/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.105955223611119
      energy_kj: 5.2321692975915735
      frontend_cost: 58.111965402671174
      frontend_expanded_nodes: 14181
      frontend_path_length_m: 14.996451623909328
      max_acc: 0.7857921818178095
      max_speed: 2.000175851335435
      min_clearance_m: 0.039018385990371364
      pce: 3.057468963702249
      rce: 0
      sorr: 5.220779863284705
      time_cost: 12.105955223611119
      total_cost: 20.384204050598072
  ompl_fmt/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.14333314665275
      energy_kj: 3.2068791071392604
      frontend_cost: 6.555280358710794
      frontend_expanded_nodes: 7755
      frontend_path_length_m: 6.34062064936469
      max_acc: 0.6070382762531438
      max_speed: 1.4021450214529654
      min_clearance_m: 0.03959656690266904
      pce: 1.6577791432690792
      rce: 0.00044336058772208667
      sorr: 0.09073201510725429
      time_cost: 8.14333314665275
      total_cost: 9.892287665616806
  ompl_fmt/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.915352147138589
      energy_kj: 3.1910157395707244
      frontend_cost: 11.056246479428832
      frontend_expanded_nodes: 8197
      frontend_path_length_m: 6.299319877210368
      max_acc: 0.6354785024925326
      max_speed: 1.4438795205646036
      min_clearance_m: 0.040564644615152315
      pce: 1.7591976255087636
      rce: 0
      sorr: 0.8965908420301081
      time_cost: 7.915352147138589
      total_cost: 10.57114061467746
  ompl_fmt/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.319341874065074
      energy_kj: 3.267570340316644
      frontend_cost: 6.385029409125316
      frontend_expanded_nodes: 8489
      frontend_path_length_m: 6.385029409125315
      max_acc: 0.5880365540957465
      max_speed: 1.3756853175230728
      min_clearance_m: 0.03652305276946203
      pce: 1.6611727346861203
      rce: 0
      sorr: 0
      time_cost: 8.319341874065074
      total_cost: 9.980514608751195
  ompl_fmt/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.092346978215524
      energy_kj: 3.49652908868461
      frontend_cost: 24.31243132139758
      frontend_expanded_nodes: 7540
      frontend_path_length_m: 6.274098574893214
      max_acc: 0.6140244076717019
      max_speed: 1.3653129359724574
      min_clearance_m: 0.03705473228006799
      pce: 2.3340836892107695
      rce: 0
      sorr: 3.489882571859066
      time_cost: 8.092346978215524
      total_cost: 13.916313239285358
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
      duration_s: 15.407185234566189
      energy_kj: 6.1034566177825775
      frontend_cost: 16.654427071420695
      frontend_expanded_nodes: 60282
      frontend_path_length_m: 16.337398199551778
      max_acc: 0.7802107722545809
      max_speed: 1.7194063631792702
      min_clearance_m: 0.0341183750633418
      pce: 3.217888148313293
      rce: 0.021601502540630615
      sorr: 0.5508490851072088
      time_cost: 15.407185234566189
      total_cost: 19.19752397052732
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.20282400570939
      energy_kj: 6.130007841893421
      frontend_cost: 29.030343406130307
      frontend_expanded_nodes: 60084
      frontend_path_length_m: 16.54009971794802
      max_acc: 0.8182325797610227
      max_speed: 1.7462890853998705
      min_clearance_m: 0.03696867459808101
      pce: 3.4397305856717213
      rce: 0
      sorr: 1.7220601842008232
      time_cost: 15.20282400570939
      total_cost: 20.364614775581934
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.505818350889754
      energy_kj: 6.483360212586966
      frontend_cost: 17.10128097146776
      frontend_expanded_nodes: 60310
      frontend_path_length_m: 17.10128097146776
      max_acc: 0.6968950119012368
      max_speed: 1.4949030903019667
      min_clearance_m: 0.030108421015498224
      pce: 3.2714044407734177
      rce: 0
      sorr: 0
      time_cost: 16.505818350889754
      total_cost: 19.77722279166317
  ompl_informed_rrtstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.418628182026595
      energy_kj: 5.36908659052032
      frontend_cost: 59.0965649672469
      frontend_expanded_nodes: 60071
      frontend_path_length_m: 15.25053871749778
      max_acc: 0.8003865171111971
      max_speed: 1.8745880953754552
      min_clearance_m: 0.03460410520868086
      pce: 3.5275734764030675
      rce: 0
      sorr: 5.355622315197389
      time_cost: 12.418628182026595
      total_cost: 21.30182397362705
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.130874880164544
      energy_kj: 3.2048919696864266
      frontend_cost: 6.334832689710677
      frontend_expanded_nodes: 60025
      frontend_path_length_m: 6.317268748307022
      max_acc: 0.6028700836069841
      max_speed: 1.402361722161994
      min_clearance_m: 0.03902306280300884
      pce: 1.6515059395673928
      rce: 0.00038824889951511344
      sorr: 0.1226224630775059
      time_cost: 8.130874880164544
      total_cost: 9.905391531708958
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.899121071334131
      energy_kj: 3.1844859800113947
      frontend_cost: 11.007963390601091
      frontend_expanded_nodes: 60023
      frontend_path_length_m: 6.2718104599016105
      max_acc: 0.6386904945850636
      max_speed: 1.4464568921717793
      min_clearance_m: 0.040592058154475204
      pce: 1.7553007004366687
      rce: 0
      sorr: 0.894752309308846
      time_cost: 7.899121071334131
      total_cost: 10.549174081079645
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.302337897141696
      energy_kj: 3.2608961215686536
      frontend_cost: 6.259106971244089
      frontend_expanded_nodes: 60136
      frontend_path_length_m: 6.25910697124409
      max_acc: 0.5899028131698896
      max_speed: 1.3745229857611703
      min_clearance_m: 0.03606479180869648
      pce: 1.656788229958072
      rce: 0
      sorr: 0
      time_cost: 8.302337897141696
      total_cost: 9.959126127099768
  ompl_informed_rrtstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.365426490332169
      energy_kj: 3.1834764707707683
      frontend_cost: 24.25863476441164
      frontend_expanded_nodes: 60036
      frontend_path_length_m: 6.2602157780063585
      max_acc: 0.7191643080008386
      max_speed: 1.5504925737732642
      min_clearance_m: 0.04508360901842228
      pce: 2.103523345839861
      rce: 0
      sorr: 3.176392907040927
      time_cost: 7.365426490332169
      total_cost: 12.645342743212957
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
    attempts: 2
    metrics:
      duration_s: 19.080925885401363
      energy_kj: 7.546624447953177
      frontend_cost: 22.65310846506025
      frontend_expanded_nodes: 3788
      frontend_path_length_m: 19.65068688641353
      max_acc: 0.7931563872157278
      max_speed: 1.451816333609378
      min_clearance_m: 0.09954596969370473
      pce: 4.031687167874312
      rce: 0.01491024259483324
      sorr: 0.5411334552569826
      time_cost: 19.080925885401363
      total_cost: 23.668656751127493
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.33256507974411
      energy_kj: 6.182010235718225
      frontend_cost: 29.067002027868643
      frontend_expanded_nodes: 4269
      frontend_path_length_m: 16.560986051353353
      max_acc: 0.7988476589464398
      max_speed: 1.7453478746912967
      min_clearance_m: 0.03189352442153512
      pce: 3.329590719190438
      rce: 0
      sorr: 1.7367562655182422
      time_cost: 15.33256507974411
      total_cost: 20.39891206445279
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.512148306609895
      energy_kj: 6.4858200102909604
      frontend_cost: 16.556324559559908
      frontend_expanded_nodes: 4622
      frontend_path_length_m: 16.55632455955991
      max_acc: 0.683341677212927
      max_speed: 1.4972801658109516
      min_clearance_m: 0.031866363894188746
      pce: 3.269126202861739
      rce: 0
      sorr: 0
      time_cost: 16.512148306609895
      total_cost: 19.781274509471633
  ompl_lazyprmstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.399022107248587
      energy_kj: 5.360667530136484
      frontend_cost: 64.33908289106134
      frontend_expanded_nodes: 4460
      frontend_path_length_m: 16.60342993864544
      max_acc: 0.8204889633976499
      max_speed: 1.912416030623796
      min_clearance_m: 0.03899326513209191
      pce: 3.5402744275100724
      rce: 0
      sorr: 5.347167055078682
      time_cost: 12.399022107248587
      total_cost: 21.28646358983734
  ompl_lazyprmstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.16484768692122
      energy_kj: 3.2157466972594104
      frontend_cost: 7.066928508366311
      frontend_expanded_nodes: 1001
      frontend_path_length_m: 6.8079561656820164
      max_acc: 0.6028581737006663
      max_speed: 1.4012551867391487
      min_clearance_m: 0.03874464165164008
      pce: 1.6721449483691224
      rce: 0.0004083819395047023
      sorr: 0.09551632764427025
      time_cost: 8.16484768692122
      total_cost: 9.932917344874118
  ompl_lazyprmstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.916109159888731
      energy_kj: 3.1913237267663686
      frontend_cost: 11.391086437543436
      frontend_expanded_nodes: 960
      frontend_path_length_m: 6.490095615470588
      max_acc: 0.6356999052045027
      max_speed: 1.4446869570175407
      min_clearance_m: 0.04158530782437484
      pce: 1.7607463539263257
      rce: 0
      sorr: 0.896676590672317
      time_cost: 7.916109159888731
      total_cost: 10.573532104487374
  ompl_lazyprmstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.31994776861224
      energy_kj: 3.26779582104364
      frontend_cost: 6.520795273250459
      frontend_expanded_nodes: 947
      frontend_path_length_m: 6.52079527325046
      max_acc: 0.5850342619011673
      max_speed: 1.3676100936592428
      min_clearance_m: 0.03630099063897905
      pce: 1.658932405775692
      rce: 0
      sorr: 0
      time_cost: 8.31994776861224
      total_cost: 9.978880174387932
  ompl_lazyprmstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.375224977602401
      energy_kj: 3.187706098040441
      frontend_cost: 25.331005073284228
      frontend_expanded_nodes: 792
      frontend_path_length_m: 6.536953086057388
      max_acc: 0.7217297321846442
      max_speed: 1.5538973748740228
      min_clearance_m: 0.043006032470308396
      pce: 2.1093325853986973
      rce: 0
      sorr: 3.1806185748292957
      time_cost: 7.375224977602401
      total_cost: 12.665176137830393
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
      duration_s: 18.28916945809338
      energy_kj: 7.198821004191203
      frontend_cost: 23.946917962361074
      frontend_expanded_nodes: 20260
      frontend_path_length_m: 17.854100650010963
      max_acc: 0.6854859703106656
      max_speed: 1.4290063466502863
      min_clearance_m: 0.03399209353002977
      pce: 3.7341841116882404
      rce: 0.0006915091383675094
      sorr: 0.16888994496551116
      time_cost: 18.28916945809338
      total_cost: 22.1929350238855
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 14.254478764878126
      energy_kj: 5.751062840506202
      frontend_cost: 30.369108508646473
      frontend_expanded_nodes: 20207
      frontend_path_length_m: 17.302863972826966
      max_acc: 0.8434425748690341
      max_speed: 1.9991351053337951
      min_clearance_m: 0.03272547024353909
      pce: 3.1926935683582176
      rce: 0
      sorr: 1.6146388538279224
      time_cost: 14.254478764878126
      total_cost: 19.061811187064265
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.32504992089916
      energy_kj: 6.805406965627467
      frontend_cost: 17.095557326047047
      frontend_expanded_nodes: 20019
      frontend_path_length_m: 17.095557326047043
      max_acc: 0.743649429974142
      max_speed: 1.4796814478600593
      min_clearance_m: 0.03439903815211904
      pce: 3.4767691116474593
      rce: 0
      sorr: 0
      time_cost: 17.32504992089916
      total_cost: 20.80181903254662
  ompl_prmstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.473350162882298
      energy_kj: 5.394643459717533
      frontend_cost: 62.299561315379535
      frontend_expanded_nodes: 20089
      frontend_path_length_m: 16.077108235593453
      max_acc: 0.8657894462946459
      max_speed: 1.9688787085968056
      min_clearance_m: 0.03561386343357131
      pce: 3.587197335853348
      rce: 0
      sorr: 5.379221561225795
      time_cost: 12.473350162882298
      total_cost: 21.439769059961442
  ompl_prmstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.203232190165046
      energy_kj: 3.2289156809649495
      frontend_cost: 8.388173604380995
      frontend_expanded_nodes: 20032
      frontend_path_length_m: 6.7686305889598435
      max_acc: 0.5981248847785516
      max_speed: 1.3950056174084449
      min_clearance_m: 0.0377857874915935
      pce: 1.634804734548812
      rce: 0.0003999353657561647
      sorr: 0.07531178106474319
      time_cost: 8.203232190165046
      total_cost: 9.913748641144357
  ompl_prmstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.940190789814309
      energy_kj: 3.200977785984633
      frontend_cost: 12.059271842147888
      frontend_expanded_nodes: 20051
      frontend_path_length_m: 6.870795695377162
      max_acc: 0.6346109409639754
      max_speed: 1.4448675165656713
      min_clearance_m: 0.040242980854526045
      pce: 1.7632531095321384
      rce: 0
      sorr: 0.8994043744082855
      time_cost: 7.940190789814309
      total_cost: 10.602848273754734
  ompl_prmstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.338141806183394
      energy_kj: 3.2749558324549253
      frontend_cost: 6.739321827643225
      frontend_expanded_nodes: 20086
      frontend_path_length_m: 6.739321827643226
      max_acc: 0.5868428849161467
      max_speed: 1.377539002584277
      min_clearance_m: 0.038890672061496094
      pce: 1.664136454090336
      rce: 0
      sorr: 0
      time_cost: 8.338141806183394
      total_cost: 10.00227826027373
  ompl_prmstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.368736668246258
      energy_kj: 3.1849061154449347
      frontend_cost: 25.53550275478795
      frontend_expanded_nodes: 20030
      frontend_path_length_m: 6.589726041921753
      max_acc: 0.7197870567959568
      max_speed: 1.5510425539908779
      min_clearance_m: 0.045191540177294764
      pce: 2.1052546600566826
      rce: 0
      sorr: 3.177820444965766
      time_cost: 7.368736668246258
      total_cost: 12.651811773268706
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
      duration_s: 18.872609080446704
      energy_kj: 7.499054007880949
      frontend_cost: 38.056127544471295
      frontend_expanded_nodes: 2179
      frontend_path_length_m: 19.845669815171174
      max_acc: 0.8335770224949555
      max_speed: 1.7544682623150705
      min_clearance_m: 0.09983659017953941
      pce: 4.051011398708697
      rce: 0.018904285305555886
      sorr: 0.9231760649431293
      time_cost: 18.872609080446704
      total_cost: 23.865700829404087
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.554182776098887
      energy_kj: 7.080577487063758
      frontend_cost: 36.47336336403097
      frontend_expanded_nodes: 2100
      frontend_path_length_m: 20.780775992792528
      max_acc: 0.8749832407525316
      max_speed: 1.5750881143315103
      min_clearance_m: 0.04310209196790699
      pce: 3.8793821924189196
      rce: 0
      sorr: 1.9884042078984157
      time_cost: 17.554182776098887
      total_cost: 23.421969176416223
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.810479859889075
      energy_kj: 7.0000027543027725
      frontend_cost: 20.131374542709906
      frontend_expanded_nodes: 2940
      frontend_path_length_m: 20.131374542709906
      max_acc: 0.8353589626265957
      max_speed: 1.5492403733401094
      min_clearance_m: 0.042608395360266546
      pce: 3.5664817569140097
      rce: 0
      sorr: 0
      time_cost: 17.810479859889075
      total_cost: 21.376961616803083
  ompl_rrtconnect/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 13.34578390401113
      energy_kj: 5.767551421030695
      frontend_cost: 62.62186731000175
      frontend_expanded_nodes: 1044
      frontend_path_length_m: 16.160282855500075
      max_acc: 0.7933553751546779
      max_speed: 1.9999875882932088
      min_clearance_m: 0.03464273778695713
      pce: 3.3242090942896505
      rce: 0
      sorr: 5.75546485831482
      time_cost: 13.34578390401113
      total_cost: 22.4254578566156
  ompl_rrtconnect/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.513446026934085
      energy_kj: 3.346417343291657
      frontend_cost: 9.663928555103798
      frontend_expanded_nodes: 286
      frontend_path_length_m: 7.032221386996822
      max_acc: 0.6303716906511019
      max_speed: 1.4071433323219344
      min_clearance_m: 0.040570640882755526
      pce: 1.7222841482080187
      rce: 0.001394294157413901
      sorr: 0.014933899944054337
      time_cost: 8.513446026934085
      total_cost: 10.252058369243572
  ompl_rrtconnect/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.332083226095872
      energy_kj: 3.3599914314474053
      frontend_cost: 12.100181073664949
      frontend_expanded_nodes: 298
      frontend_path_length_m: 6.894103794313819
      max_acc: 0.6514938145970757
      max_speed: 1.4306005480657273
      min_clearance_m: 0.0415434112862586
      pce: 1.8506153162633507
      rce: 0
      sorr: 0.9437949666270387
      time_cost: 8.332083226095872
      total_cost: 11.126493508986261
  ompl_rrtconnect/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 9.053979424982654
      energy_kj: 3.5574849694199084
      frontend_cost: 8.195504682192396
      frontend_expanded_nodes: 302
      frontend_path_length_m: 8.195504682192393
      max_acc: 0.7048271661023878
      max_speed: 1.4924157341373447
      min_clearance_m: 0.03524202073858088
      pce: 1.813063789203143
      rce: 0
      sorr: 0
      time_cost: 9.053979424982654
      total_cost: 10.867043214185797
  ompl_rrtconnect/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.550196231163751
      energy_kj: 3.694579156728799
      frontend_cost: 26.93583632184422
      frontend_expanded_nodes: 182
      frontend_path_length_m: 6.9510979696786945
      max_acc: 0.6854630601036842
      max_speed: 1.2633194064655682
      min_clearance_m: 0.037550687211350166
      pce: 2.438621862813037
      rce: 0
      sorr: 3.6873333401843977
      time_cost: 8.550196231163751
      total_cost: 14.676151434161186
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
      duration_s: 15.407185234566189
      energy_kj: 6.1034566177825775
      frontend_cost: 16.654427071420695
      frontend_expanded_nodes: 60107
      frontend_path_length_m: 16.337398199551778
      max_acc: 0.7802107722545809
      max_speed: 1.7194063631792702
      min_clearance_m: 0.0341183750633418
      pce: 3.217888148313293
      rce: 0.021601502540630615
      sorr: 0.5508490851072088
      time_cost: 15.407185234566189
      total_cost: 19.19752397052732
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 15.20282400570939
      energy_kj: 6.130007841893421
      frontend_cost: 29.030343406130307
      frontend_expanded_nodes: 60084
      frontend_path_length_m: 16.54009971794802
      max_acc: 0.8182325797610227
      max_speed: 1.7462890853998705
      min_clearance_m: 0.03696867459808101
      pce: 3.4397305856717213
      rce: 0
      sorr: 1.7220601842008232
      time_cost: 15.20282400570939
      total_cost: 20.364614775581934
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 16.505818350889754
      energy_kj: 6.483360212586966
      frontend_cost: 17.10128097146776
      frontend_expanded_nodes: 60310
      frontend_path_length_m: 17.10128097146776
      max_acc: 0.6968950119012368
      max_speed: 1.4949030903019667
      min_clearance_m: 0.030108421015498224
      pce: 3.2714044407734177
      rce: 0
      sorr: 0
      time_cost: 16.505818350889754
      total_cost: 19.77722279166317
  ompl_rrtstar/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 12.418628182026595
      energy_kj: 5.36908659052032
      frontend_cost: 59.0965649672469
      frontend_expanded_nodes: 60071
      frontend_path_length_m: 15.25053871749778
      max_acc: 0.8003865171111971
      max_speed: 1.8745880953754552
      min_clearance_m: 0.03460410520868086
      pce: 3.5275734764030675
      rce: 0
      sorr: 5.355622315197389
      time_cost: 12.418628182026595
      total_cost: 21.30182397362705
  ompl_rrtstar/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.150454652921512
      energy_kj: 3.2098897138248503
      frontend_cost: 6.393699110650416
      frontend_expanded_nodes: 60027
      frontend_path_length_m: 6.392561436408338
      max_acc: 0.6078329458193319
      max_speed: 1.406671273157635
      min_clearance_m: 0.039329302713727365
      pce: 1.6616871111708924
      rce: 0.0003639524554537811
      sorr: 0.09293694635877539
      time_cost: 8.150454652921512
      total_cost: 9.905442662906633
  ompl_rrtstar/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.899121071334131
      energy_kj: 3.1844859800113947
      frontend_cost: 11.007963390601091
      frontend_expanded_nodes: 60006
      frontend_path_length_m: 6.2718104599016105
      max_acc: 0.6386904945850636
      max_speed: 1.4464568921717793
      min_clearance_m: 0.040592058154475204
      pce: 1.7553007004366687
      rce: 0
      sorr: 0.894752309308846
      time_cost: 7.899121071334131
      total_cost: 10.549174081079645
  ompl_rrtstar/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.31223743753316
      energy_kj: 3.2647781232060766
      frontend_cost: 6.29893573130076
      frontend_expanded_nodes: 60090
      frontend_path_length_m: 6.29893573130076
      max_acc: 0.5894433245862987
      max_speed: 1.3708184225103646
      min_clearance_m: 0.040428674446753875
      pce: 1.6600128701998464
      rce: 0
      sorr: 0
      time_cost: 8.31223743753316
      total_cost: 9.972250307733006
  ompl_rrtstar/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.365426490332169
      energy_kj: 3.1834764707707683
      frontend_cost: 24.25863476441164
      frontend_expanded_nodes: 60090
      frontend_path_length_m: 6.2602157780063585
      max_acc: 0.7191643080008386
      max_speed: 1.5504925737732642
      min_clearance_m: 0.04508360901842228
      pce: 2.103523345839861
      rce: 0
      sorr: 3.176392907040927
      time_cost: 7.365426490332169
      total_cost: 12.645342743212957
  ompl_sst/minco_shape_adaptive/grasp_transport/adaptive:
    expect: no_path
    reason: the cross-shaped opening leaves 2 cm per side beyond the 2 cm margin for the ring and the hanging payload, a window of about 4 x 4 cm in (y, z) that this sampling planner does not hit within its state-check limit (grid_settings.yaml); docs/FRONTENDS.md, Known limits
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/grasp_transport/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 10.516806358504711
      energy_kj: 5.040177725697284
      frontend_cost: 276.88650565346876
      frontend_expanded_nodes: 100005
      frontend_path_length_m: 13.994610483353862
      max_acc: 0.6031905842215853
      max_speed: 1.0001425671393371
      min_clearance_m: 0.014642034290864542
      pce: 2.044643882223709
      rce: 0
      sorr: 2.6369378356278657
      time_cost: 10.516806358504711
      total_cost: 15.198388076356286
  ompl_sst/minco_shape_adaptive/grasp_transport/max_size:
    expect: no_path
    reason: "infeasible: the wall at x = 4 closes the whole cross-section except a cross-shaped opening sized for the grasp radius (bar 2 x 0.15 + 0.08 = 0.38 m wide); the ring at r_max = 0.211 m is 0.422 m wide, so no front-end can find a path"
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/grasp_transport/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.555294548801314
      energy_kj: 4.261185599913579
      frontend_cost: 248.84472821368803
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 11.862646426703947
      max_acc: 0.5627914227060167
      max_speed: 1.0001453221675052
      min_clearance_m: 0.019950904523126107
      pce: 1.2082682139924417
      rce: 0
      sorr: 3.689532026166682
      time_cost: 8.555294548801314
      total_cost: 13.453094788960438
  ompl_sst/minco_shape_adaptive/narrow_gaps/adaptive:
    expect: no_path
    reason: SST draws radius accelerations at random (docs/FRONTENDS.md), so in adaptive mode its tree does not get through the two walls of the 16 m corridor (a 0.40 m gap at a small radius or the open end) within 100,000 state checks; in the fixed-radius modes, with the radius pinned, it does
    observed: "OMPL SST: Approximate solution"
    attempts: 0
  ompl_sst/minco_shape_adaptive/narrow_gaps/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 20.26892287121691
      energy_kj: 8.172006128936104
      frontend_cost: 501.9171246913752
      frontend_expanded_nodes: 100000
      frontend_path_length_m: 38.63101553887076
      max_acc: 0.7081374603319434
      max_speed: 1.2971518928033021
      min_clearance_m: 0.038723227783324196
      pce: 4.685432599757106
      rce: 0
      sorr: 2.2959093021169945
      time_cost: 20.26892287121691
      total_cost: 27.250264773091008
  ompl_sst/minco_shape_adaptive/narrow_gaps/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 19.845679513198448
      energy_kj: 7.79817311558743
      frontend_cost: 446.5825753702512
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 34.05906343370158
      max_acc: 0.8506733044918156
      max_speed: 1.6387825179185964
      min_clearance_m: 0.03675490154553186
      pce: 3.991585801087697
      rce: 0
      sorr: 0
      time_cost: 19.845679513198448
      total_cost: 23.837265314286146
  ompl_sst/minco_shape_adaptive/narrow_gaps/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 17.76510454210303
      energy_kj: 7.677488683348696
      frontend_cost: 364.91495758330524
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 29.256125958927818
      max_acc: 0.7746180852325134
      max_speed: 1.3942854154523863
      min_clearance_m: 0.04388061756627578
      pce: 5.045455953605491
      rce: 0
      sorr: 7.661328523805512
      time_cost: 17.76510454210303
      total_cost: 30.47188901951403
  ompl_sst/minco_shape_adaptive/pillars/adaptive:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.521235233003228
      energy_kj: 3.3488474551827507
      frontend_cost: 187.36404345410244
      frontend_expanded_nodes: 100001
      frontend_path_length_m: 14.437252071978689
      max_acc: 0.6304370259836025
      max_speed: 1.4014605386561603
      min_clearance_m: 0.03998133340078157
      pce: 1.7086799022616406
      rce: 0.005728187828260857
      sorr: 0.008572043336921246
      time_cost: 8.521235233003228
      total_cost: 10.244215366430051
  ompl_sst/minco_shape_adaptive/pillars/fixed:
    expect: success
    attempts: 1
    metrics:
      duration_s: 7.886706924890561
      energy_kj: 3.1794878219207585
      frontend_cost: 145.51474825939505
      frontend_expanded_nodes: 100002
      frontend_path_length_m: 8.865996899974053
      max_acc: 0.638094990285286
      max_speed: 1.4500282230787551
      min_clearance_m: 0.04018665809416773
      pce: 1.7552127278543859
      rce: 0
      sorr: 0.8933461292923147
      time_cost: 7.886706924890561
      total_cost: 10.53526578203726
  ompl_sst/minco_shape_adaptive/pillars/max_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.307706832037226
      energy_kj: 3.2630026171442124
      frontend_cost: 118.06106419286337
      frontend_expanded_nodes: 100003
      frontend_path_length_m: 8.026245872800084
      max_acc: 0.5886349785292956
      max_speed: 1.3670366420335551
      min_clearance_m: 0.03601195372432886
      pce: 1.6587210377393287
      rce: 0
      sorr: 0
      time_cost: 8.307706832037226
      total_cost: 9.966427869776554
  ompl_sst/minco_shape_adaptive/pillars/min_size:
    expect: success
    attempts: 1
    metrics:
      duration_s: 8.029015819747713
      energy_kj: 3.4691334307324
      frontend_cost: 137.33479143993418
      frontend_expanded_nodes: 100005
      frontend_path_length_m: 8.331334287102942
      max_acc: 0.6220134704978855
      max_speed: 1.3534810638750177
      min_clearance_m: 0.040934099333197166
      pce: 2.290283818652626
      rce: 0
      sorr: 3.4625705563474325
      time_cost: 8.029015819747713
      total_cost: 13.781870194747771
