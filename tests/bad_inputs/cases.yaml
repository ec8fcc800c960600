# Bad-input corpus for the real `morphplan` binary (run by test_bad_inputs.cpp).
# Each case: args ({tmp} = a fresh scratch dir, {src} = the repository), files to create in
# {tmp} (text, {random_bytes: N}, {truncate: path, bytes: N}, {copy: path}), the expected exit
# code (2 bad input, 1 valid input without a solution), a substring the error line must hold
# (the file or option at fault), and outputs that must not exist afterwards.
fixtures:
  scene: &scene |
    name: box_room
    map:
      resolution: 0.1
      primitives:
        - {type: box, centre: [3.0, 2.0, 1.5], size: [0.6, 0.6, 3.0]}
    bounds: {min: [0, 0, 0], max: [6, 4, 3]}
    start: {position: [0.8, 2.0, 1.5]}
    goal: {position: [5.2, 2.0, 1.5]}
  pipeline: &pipeline |
    mode: adaptive
    time_budget_s: {frontend: 1.0, optimizer: 1.0, total: 5.0}
    frontend: {type: kinodynamic_astar}
    optimizer: {type: minco_shape_adaptive}
cases:
  # ---- command line itself
  - {name: unknown_command, args: [teleport], stderr: "teleport"}
  - {name: no_command, args: [], stderr: "error: "}
  - {name: scene_no_subcommand, args: [scene], stderr: "error: "}
  # ---- scene generate
  - {name: generate_unknown_preset, args: [scene, generate, --preset, tunnels, --seed, "1", --out, "{tmp}/o"], stderr: "tunnels", no_output: ["{tmp}/o/tunnels.yaml"]}
  - {name: generate_bad_seed, args: [scene, generate, --preset, narrow_gaps, --seed, abc, --out, "{tmp}/o"], stderr: "--seed"}
  - {name: generate_negative_seed, args: [scene, generate, --preset, narrow_gaps, --seed, "-3", --out, "{tmp}/o"], stderr: "--seed"}
  - {name: generate_negative_obstacle_speed, args: [scene, generate, --preset, crossing, --obstacle-speed, "-1", --out, "{tmp}/o"], stderr: "--obstacle-speed", no_output: ["{tmp}/o/crossing.yaml"]}
  - {name: generate_nan_obstacle_speed, args: [scene, generate, --preset, crossing, --obstacle-speed, nan, --out, "{tmp}/o"], stderr: "--obstacle-speed", no_output: ["{tmp}/o/crossing.yaml"]}
  - {name: generate_negative_moving_obstacles, args: [scene, generate, --preset, narrow_gaps, --moving-obstacles, "-4", --out, "{tmp}/o"], stderr: "--moving-obstacles", no_output: ["{tmp}/o/narrow_gaps.yaml"]}
  - {name: generate_moving_obstacles_grasp, args: [scene, generate, --preset, grasp_transport, --moving-obstacles, "2", --out, "{tmp}/o"], stderr: "--moving-obstacles", no_output: ["{tmp}/o/grasp_transport.yaml"]}
  - {name: generate_crossing_length, args: [scene, generate, --preset, crossing, --length, "20", --out, "{tmp}/o"], stderr: "--length", no_output: ["{tmp}/o/crossing.yaml"]}
  - name: generate_out_is_a_file
    files: {blocker: "x"}
    args: [scene, generate, --preset, narrow_gaps, --seed, "1", --out, "{tmp}/blocker"]
    stderr: "{tmp}/blocker"
  # ---- scene info: files
  - {name: info_missing_file, args: [scene, info, "{tmp}/nope.yaml"], stderr: "{tmp}/nope.yaml"}
  - {name: info_empty_file, files: {e.yaml: ""}, args: [scene, info, "{tmp}/e.yaml"], stderr: "{tmp}/e.yaml"}
  - {name: info_malformed_yaml, files: {m.yaml: "name: [unclosed\nmap: {"}, args: [scene, info, "{tmp}/m.yaml"], stderr: "{tmp}/m.yaml"}
  - {name: info_binary_yaml, files: {b.yaml: {random_bytes: 512, seed: 3}}, args: [scene, info, "{tmp}/b.yaml"], stderr: "{tmp}/b.yaml"}
  - {name: info_truncated_bt, files: {t.bt: {truncate: "{src}/configs/maps/geb079.bt", bytes: 4000}}, args: [scene, info, "{tmp}/t.bt"], stderr: "{tmp}/t.bt"}
  - {name: info_header_only_bt, files: {h.bt: {truncate: "{src}/configs/maps/geb079.bt", bytes: 60}}, args: [scene, info, "{tmp}/h.bt"], stderr: "{tmp}/h.bt"}
  - {name: info_random_bt, files: {r.bt: {random_bytes: 4096, seed: 7}}, args: [scene, info, "{tmp}/r.bt"], stderr: "{tmp}/r.bt"}
  - {name: info_random_ot, files: {r.ot: {random_bytes: 4096, seed: 8}}, args: [scene, info, "{tmp}/r.ot"], stderr: "{tmp}/r.ot"}
  - {name: info_directory, args: [scene, info, "{tmp}"], stderr: "{tmp}"}
  # ---- scene YAML: dynamic_obstacles (issue 17), through scene info and plan
  - name: dynamic_unknown_key_info
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, colour: red, motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}}}
"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "colour"
  - name: dynamic_unknown_key_plan
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, colour: red, motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}}}
", p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    stderr: "colour"
    no_output: ["{tmp}/o.json"]
  - name: dynamic_negative_size_info
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: box, size_m: [0.4,-0.4,1], motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}}}
"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "dynamic_obstacles[0].size_m"
  - name: dynamic_negative_size_plan
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: box, size_m: [0.4,-0.4,1], motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}}}
", p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    stderr: "dynamic_obstacles[0].size_m"
    no_output: ["{tmp}/o.json"]
  - name: dynamic_non_increasing_times_info
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {waypoints: [{t_s: 1, position: [3,1,1.5]}, {t_s: 0.5, position: [3,2,1.5]}]}}
"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "dynamic_obstacles[0].motion.waypoints[1].t_s"
  - name: dynamic_non_increasing_times_plan
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {waypoints: [{t_s: 1, position: [3,1,1.5]}, {t_s: 0.5, position: [3,2,1.5]}]}}
", p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    stderr: "dynamic_obstacles[0].motion.waypoints[1].t_s"
    no_output: ["{tmp}/o.json"]
  - name: dynamic_two_motions_info
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}, bounce: {start: [3,1,1.5], velocity_mps: [0,1,0], box_min: [0,0,0], box_max: [6,4,3]}}}
"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "dynamic_obstacles[0].motion: has both"
  - name: dynamic_two_motions_plan
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {constant_velocity: {start: [3,1,1.5], velocity_mps: [0,0.5,0]}, bounce: {start: [3,1,1.5], velocity_mps: [0,1,0], box_min: [0,0,0], box_max: [6,4,3]}}}
", p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    stderr: "dynamic_obstacles[0].motion: has both"
    no_output: ["{tmp}/o.json"]
  - name: dynamic_no_motion_info
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {}}
"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "dynamic_obstacles[0].motion: needs exactly one"
  - name: dynamic_no_motion_plan
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [3,2,1.5], size: [0.6,0.6,3]}]}\nbounds: {min: [0,0,0], max: [6,4,3]}\nstart: {position: [0.8,2,1.5]}\ngoal: {position: [5.2,2,1.5]}\ndynamic_obstacles:\n  - {shape: sphere, radius_m: 0.2, motion: {}}
", p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    stderr: "dynamic_obstacles[0].motion: needs exactly one"
    no_output: ["{tmp}/o.json"]
  # ---- scene YAML fields
  - name: scene_unknown_key
    files: {s.yaml: "name: a\nmap: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\ncolour: red\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "colour"
  - name: scene_nan_bounds
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,.nan,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "{tmp}/s.yaml"
  - name: scene_inverted_bounds
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [4,4,3], max: [0,0,0]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "bounds"
  - name: scene_negative_resolution
    files: {s.yaml: "map: {resolution: -0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "resolution"
  - name: scene_start_outside_bounds
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\nstart: {position: [9, 1, 1]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "start"
  - name: scene_goal_wrong_type
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\ngoal: {position: up}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "goal"
  - name: scene_map_file_missing
    files: {s.yaml: "map: {file: nowhere.bt}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "nowhere.bt"
  - name: scene_negative_box_size
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [1,-1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "size"
  - name: scene_unknown_primitive
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: cone, centre: [1,1,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "cone"
  - name: scene_empty_map
    files: {s.yaml: "map: {resolution: 0.1, primitives: []}\nbounds: {min: [0,0,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "{tmp}/s.yaml"
  - name: scene_infinite_centre
    files: {s.yaml: "map: {resolution: 0.1, primitives: [{type: box, centre: [1,.inf,1], size: [1,1,1]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\n"}
    args: [scene, info, "{tmp}/s.yaml"]
    stderr: "centre"
  # ---- check
  - {name: check_radius_too_small, files: {s.yaml: *scene}, args: [check, --scene, "{tmp}/s.yaml", --position, "1,1,1", --radius, "0.05"], stderr: "--radius"}
  - {name: check_radius_nan, files: {s.yaml: *scene}, args: [check, --scene, "{tmp}/s.yaml", --position, "1,1,1", --radius, "nan"], stderr: "--radius"}
  - {name: check_position_two_numbers, files: {s.yaml: *scene}, args: [check, --scene, "{tmp}/s.yaml", --position, "1,1", --radius, "0.2"], stderr: "--position"}
  - {name: check_position_outside, files: {s.yaml: *scene}, args: [check, --scene, "{tmp}/s.yaml", --position, "100,1,1", --radius, "0.2"], stderr: "--position"}
  - {name: check_scene_missing, args: [check, --scene, "{tmp}/none.yaml", --position, "1,1,1", --radius, "0.2"], stderr: "{tmp}/none.yaml"}
  # ---- plan: pipeline
  - {name: plan_pipeline_missing, files: {s.yaml: *scene}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "{tmp}/p.yaml", no_output: ["{tmp}/o.json"]}
  - {name: plan_pipeline_empty, files: {s.yaml: *scene, p.yaml: ""}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "{tmp}/p.yaml", no_output: ["{tmp}/o.json"]}
  - {name: plan_pipeline_unknown_key, files: {s.yaml: *scene, p.yaml: "mode: adaptive\nfrontnd: {type: kinodynamic_astar}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "frontnd", no_output: ["{tmp}/o.json"]}
  - {name: plan_unknown_frontend_type, files: {s.yaml: *scene, p.yaml: "frontend: {type: dijkstra}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "dijkstra", no_output: ["{tmp}/o.json"]}
  - {name: plan_unknown_frontend_param, files: {s.yaml: *scene, p.yaml: "frontend: {type: kinodynamic_astar, params: {max_tauu: 0.5}}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "max_tauu", no_output: ["{tmp}/o.json"]}
  - {name: plan_unknown_optimizer_type, files: {s.yaml: *scene, p.yaml: "optimizer: {type: chomp}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "chomp", no_output: ["{tmp}/o.json"]}
  - {name: plan_negative_limit, files: {s.yaml: *scene, p.yaml: "limits: {max_vel: -2}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "max_vel", no_output: ["{tmp}/o.json"]}
  - {name: plan_nan_margin, files: {s.yaml: *scene, p.yaml: "safety_margin_m: .nan\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "safety_margin_m", no_output: ["{tmp}/o.json"]}
  - {name: plan_zero_budget, files: {s.yaml: *scene, p.yaml: "time_budget_s: {frontend: 0}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "frontend", no_output: ["{tmp}/o.json"]}
  - {name: plan_unknown_mode, files: {s.yaml: *scene, p.yaml: "mode: tiny\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "tiny", no_output: ["{tmp}/o.json"]}
  - {name: plan_missing_plugin_library, files: {s.yaml: *scene, p.yaml: "plugin_libraries: [/nonexistent/libx.so]\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "/nonexistent/libx.so", no_output: ["{tmp}/o.json"]}
  - {name: plan_negative_optimizer_weight, files: {s.yaml: *scene, p.yaml: "optimizer: {type: minco_shape_adaptive, params: {w_time: -1}}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "w_time", no_output: ["{tmp}/o.json"]}
  - {name: plan_retry_unknown_key, files: {s.yaml: *scene, p.yaml: "retry: {max_retry: 1}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "max_retry", no_output: ["{tmp}/o.json"]}
  - {name: plan_retry_too_many, files: {s.yaml: *scene, p.yaml: "retry: {max_retries: 50}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "retry.max_retries", no_output: ["{tmp}/o.json"]}
  - {name: plan_retry_factor_below_one, files: {s.yaml: *scene, p.yaml: "retry: {weight_factor: 0.5}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "retry.weight_factor", no_output: ["{tmp}/o.json"]}
  - {name: plan_retry_not_a_mapping, files: {s.yaml: *scene, p.yaml: "retry: 2\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "retry", no_output: ["{tmp}/o.json"]}
  - {name: plan_old_verify_retries_key, files: {s.yaml: *scene, p.yaml: "optimizer: {type: minco_shape_adaptive, params: {verify_retries: 2}}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "optimizer.params.verify_retries: moved to the pipeline's retry block", no_output: ["{tmp}/o.json"]}
  - {name: plan_old_retry_weight_factor_key, files: {s.yaml: *scene, p.yaml: "optimizer: {type: minco_shape_adaptive, params: {retry_weight_factor: 10}}\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "retry_weight_factor: moved", no_output: ["{tmp}/o.json"]}
  - {name: plan_fixed_radius_out_of_range, files: {s.yaml: *scene, p.yaml: "mode: fixed\nfixed_radius_m: 0.5\n"}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "fixed_radius_m", no_output: ["{tmp}/o.json"]}
  # ---- plan: query
  - {name: plan_start_outside_bounds, files: {s.yaml: *scene, p.yaml: *pipeline}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --start, "-5,1,1", --out, "{tmp}/o.json"], stderr: "--start", no_output: ["{tmp}/o.json"]}
  - {name: plan_goal_malformed, files: {s.yaml: *scene, p.yaml: *pipeline}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --goal, "1;2;3", --out, "{tmp}/o.json"], stderr: "--goal", no_output: ["{tmp}/o.json"]}
  - {name: plan_goal_nan, files: {s.yaml: *scene, p.yaml: *pipeline}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --goal, "1,nan,1", --out, "{tmp}/o.json"], stderr: "--goal", no_output: ["{tmp}/o.json"]}
  - {name: plan_raw_map_without_start, files: {p.yaml: *pipeline}, args: [plan, --scene, "{src}/configs/maps/geb079.bt", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"], stderr: "--start", no_output: ["{tmp}/o.json"]}
  - {name: plan_unknown_frontend_flag, files: {s.yaml: *scene, p.yaml: *pipeline}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --frontend, "astar9", --out, "{tmp}/o.json"], stderr: "astar9", no_output: ["{tmp}/o.json"]}
  - {name: plan_out_dir_missing, files: {s.yaml: *scene, p.yaml: *pipeline}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/no/such/dir/o.json"], stderr: "{tmp}/no/such/dir/o.json"}
  - name: plan_robot_without_morph_joint
    files:
      s.yaml: *scene
      p.yaml: *pipeline
      r.urdf: "<robot name='x'><link name='base'><inertial><mass value='1'/><inertia ixx='1' ixy='0' ixz='0' iyy='1' iyz='0' izz='1'/></inertial></link></robot>"
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --robot, "{tmp}/r.urdf", --robot-config, "{src}/configs/robots/rr.yaml", --out, "{tmp}/o.json"]
    stderr: "{tmp}/r.urdf"
    no_output: ["{tmp}/o.json"]
  - name: plan_robot_malformed_urdf
    files: {s.yaml: *scene, p.yaml: *pipeline, r.urdf: "<robot name='x'><link"}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --robot, "{tmp}/r.urdf", --robot-config, "{src}/configs/robots/rr.yaml", --out, "{tmp}/o.json"]
    stderr: "{tmp}/r.urdf"
    no_output: ["{tmp}/o.json"]
  - name: plan_robot_yaml_nan
    files: {s.yaml: *scene, p.yaml: *pipeline, r.yaml: "thrust_coefficient: .nan\n"}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --robot, "{src}/configs/robots/rr.urdf", --robot-config, "{tmp}/r.yaml", --out, "{tmp}/o.json"]
    stderr: "{tmp}/r.yaml"
    no_output: ["{tmp}/o.json"]
  # ---- plan: valid input without a solution (exit 1, the JSON records why)
  - name: plan_start_in_collision
    files: {s.yaml: *scene, p.yaml: *pipeline}
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --start, "3,2,1.5", --out, "{tmp}/o.json"]
    exit: 1
    stderr: "start_in_collision"
  - name: plan_goal_enclosed
    files:
      s.yaml: |
        map:
          resolution: 0.1
          primitives:
            - {type: box, centre: [5.0, 2.0, 0.5], size: [1.6, 1.6, 0.2]}
            - {type: box, centre: [5.0, 2.0, 2.5], size: [1.6, 1.6, 0.2]}
            - {type: box, centre: [4.3, 2.0, 1.5], size: [0.2, 1.6, 2.2]}
            - {type: box, centre: [5.7, 2.0, 1.5], size: [0.2, 1.6, 2.2]}
            - {type: box, centre: [5.0, 1.3, 1.5], size: [1.6, 0.2, 2.2]}
            - {type: box, centre: [5.0, 2.7, 1.5], size: [1.6, 0.2, 2.2]}
        bounds: {min: [0, 0, 0], max: [6.5, 4, 3]}
        start: {position: [0.8, 2.0, 1.5]}
        goal: {position: [5.0, 2.0, 1.5]}
      p.yaml: "time_budget_s: {frontend: 0.5, optimizer: 0.5, total: 2.0}\n"
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    exit: 1
  - name: plan_map_without_free_space
    files:
      s.yaml: "map: {resolution: 0.2, primitives: [{type: box, centre: [2, 2, 1.5], size: [4.2, 4.2, 3.2]}]}\nbounds: {min: [0,0,0], max: [4,4,3]}\nstart: {position: [1,1,1]}\ngoal: {position: [3,3,1]}\n"
      p.yaml: *pipeline
    args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{tmp}/p.yaml", --out, "{tmp}/o.json"]
    exit: 1
    stderr: "start_in_collision"
  # ---- track
  - {name: track_missing_trajectory, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"], stderr: "{tmp}/t.json", no_output: ["{tmp}/l.csv"]}
  - {name: track_malformed_json, files: {t.json: "{\"status\": \"success\", "}, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"], stderr: "{tmp}/t.json", no_output: ["{tmp}/l.csv"]}
  - {name: track_binary_json, files: {t.json: {random_bytes: 300, seed: 5}}, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"], stderr: "{tmp}/t.json", no_output: ["{tmp}/l.csv"]}
  - {name: track_no_pieces, files: {t.json: "{\"status\": \"success\", \"trajectory\": {}}"}, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"], stderr: "{tmp}/t.json", no_output: ["{tmp}/l.csv"]}
  - name: track_negative_duration
    files: {t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": -1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"}
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"]
    stderr: "{tmp}/t.json"
    no_output: ["{tmp}/l.csv"]
  - name: track_nan_coefficient
    files: {t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,\"x\"]]}]}}"}
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"]
    stderr: "{tmp}/t.json"
    no_output: ["{tmp}/l.csv"]
  - name: track_unknown_controller
    files: {t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"}
    args: [track, --trajectory, "{tmp}/t.json", --controller, pid9, --out, "{tmp}/l.csv"]
    stderr: "pid9"
    no_output: ["{tmp}/l.csv"]
  - name: track_failed_plan
    files: {t.json: "{\"status\": \"no_path\", \"trajectory\": {\"pieces\": []}}"}
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/l.csv"]
    stderr: "{tmp}/t.json"
    no_output: ["{tmp}/l.csv"]
  - name: track_disturbances_malformed
    files:
      t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"
      d.yaml: "wind: {force: [1, 2"
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --disturbances, "{tmp}/d.yaml", --out, "{tmp}/l.csv"]
    stderr: "{tmp}/d.yaml"
    no_output: ["{tmp}/l.csv"]
  - name: track_disturbances_unknown_key
    files:
      t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"
      d.yaml: "hurricane: 3\n"
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --disturbances, "{tmp}/d.yaml", --out, "{tmp}/l.csv"]
    stderr: "hurricane"
    no_output: ["{tmp}/l.csv"]
  - name: track_controller_negative_weight
    files:
      t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"
      c.yaml: "q_p: -200\n"
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --params, "{tmp}/c.yaml", --out, "{tmp}/l.csv"]
    stderr: "q_p"
    no_output: ["{tmp}/l.csv"]
  - name: track_controller_zero_horizon
    files:
      t.json: "{\"status\": \"success\", \"trajectory\": {\"pieces\": [{\"duration\": 1.0, \"coefficients\": [[0,0,1,0.2],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0],[0,0,0,0]]}]}}"
      c.yaml: "horizon: 0\n"
    args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --params, "{tmp}/c.yaml", --out, "{tmp}/l.csv"]
    stderr: "horizon"
    no_output: ["{tmp}/l.csv"]
  # ---- bench
  - {name: bench_table1_zero_runs, args: [bench, table1, --runs, "0", --out, "{tmp}/b"], stderr: "--runs"}
  - {name: bench_frontends_negative_runs, args: [bench, frontends, --runs, "-1", --out, "{tmp}/b"], stderr: "--runs"}
  - {name: bench_figure8_bad_speeds, args: [bench, figure8, --speeds, "fast", --out, "{tmp}/b"], stderr: "--speeds"}
  - {name: bench_collision_zero_theta, args: [bench, collision, --n-theta, "0", --out, "{tmp}/b"], stderr: "--n-theta"}
  - {name: bench_fly_bad_heading, args: [bench, fly, --runs, "1", --heading, sideways, --out, "{tmp}/b"], stderr: "--heading", no_output: ["{tmp}/b/fly.md"]}
  - {name: bench_unknown, args: [bench, everything, --out, "{tmp}/b"], stderr: "everything"}
  - {name: bench_table1_shard_zero, args: [bench, table1, --shard, "0/4", --out, "{tmp}/b"], stderr: "--shard"}
  - {name: bench_collision_shard_past_count, args: [bench, collision, --shard, "5/4", --out, "{tmp}/b"], stderr: "--shard"}
  - {name: bench_frontends_shard_not_a_fraction, args: [bench, frontends, --shard, "x", --out, "{tmp}/b"], stderr: "--shard"}
  - {name: bench_merge_not_a_bench_folder, args: [bench, merge, "{tmp}", --out, "{tmp}/m"], stderr: "shard.yaml", no_output: ["{tmp}/m"]}
  - {name: bench_merge_malformed_shard_file, files: {shard.yaml: "bench: [1,"}, args: [bench, merge, "{tmp}", --out, "{tmp}/m"], stderr: "shard.yaml", no_output: ["{tmp}/m"]}
  # ---- view
  - {name: view_missing_json, args: [view, "{tmp}/a.json", --out, "{tmp}/v.html"], stderr: "{tmp}/a.json", no_output: ["{tmp}/v.html"]}
  - {name: view_malformed_json, files: {a.json: "[1, 2,"}, args: [view, "{tmp}/a.json", --out, "{tmp}/v.html"], stderr: "{tmp}/a.json", no_output: ["{tmp}/v.html"]}
  - {name: view_json_not_a_plan, files: {a.json: "{\"hello\": 1}"}, args: [view, "{tmp}/a.json", --out, "{tmp}/v.html"], stderr: "{tmp}/a.json", no_output: ["{tmp}/v.html"]}
  # ---- inputs that arrived with the later commands
  - name: view_plan_from_other_scene
    files:
      a.json: {copy: "{src}/tests/fuzz/corpus/plan_json/box_room_plan.json"}
      other.yaml: "name: other_room\nmap: {resolution: 0.1, primitives: [{type: box, centre: [1,1,1], size: [0.4,0.4,2]}]}\nbounds: {min: [0,0,0], max: [3,3,3]}\n"
    args: [view, "{tmp}/a.json", --scene, "{tmp}/other.yaml", --out, "{tmp}/v.html"]
    stderr: "{tmp}/a.json"
    no_output: ["{tmp}/v.html"]
  - name: view_log_without_time_column
    files:
      a.json: {copy: "{src}/tests/fuzz/corpus/plan_json/box_room_plan.json"}
      s.yaml: *scene
      l.csv: "x,y,z\n1,2,3\n"
    args: [view, "{tmp}/a.json", --scene, "{tmp}/s.yaml", --log, "{tmp}/l.csv", --out, "{tmp}/v.html"]
    stderr: "{tmp}/l.csv"
    no_output: ["{tmp}/v.html"]
  - {name: view_nothing_to_show, args: [view, --out, "{tmp}/v.html"], stderr: "error: ", no_output: ["{tmp}/v.html"]}
  - {name: plan_csv_dir_missing, files: {s.yaml: *scene}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{src}/configs/pipelines/default.yaml", --out, "{tmp}/o.json", --csv, "{tmp}/no/dir/s.csv"], stderr: "--csv", no_output: ["{tmp}/o.json", "{tmp}/no/dir/s.csv"]}
  - {name: plan_csv_is_directory, files: {s.yaml: *scene}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{src}/configs/pipelines/default.yaml", --out, "{tmp}/o.json", --csv, "{tmp}"], stderr: "--csv", no_output: ["{tmp}/o.json"]}
  - {name: plan_bad_seed, files: {s.yaml: *scene}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{src}/configs/pipelines/default.yaml", --seed, "x1", --out, "{tmp}/o.json"], stderr: "--seed", no_output: ["{tmp}/o.json"]}
  - {name: plan_robot_without_config, files: {s.yaml: *scene}, args: [plan, --scene, "{tmp}/s.yaml", --pipeline, "{src}/configs/pipelines/default.yaml", --robot, "{src}/configs/robots/rr.urdf", --out, "{tmp}/o.json"], stderr: "--robot", no_output: ["{tmp}/o.json"]}
  - {name: generate_length_too_short, args: [scene, generate, --preset, narrow_gaps, --seed, "1", --length, "3", --out, "{tmp}/o"], stderr: "--length", no_output: ["{tmp}/o/narrow_gaps.yaml"]}
  - {name: track_bad_seed, files: {t.json: {copy: "{src}/tests/fuzz/corpus/plan_json/box_room_plan.json"}}, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --seed, "-1", --out, "{tmp}/l.csv"], stderr: "--seed", no_output: ["{tmp}/l.csv"]}
  - {name: track_out_dir_missing, files: {t.json: {copy: "{src}/tests/fuzz/corpus/plan_json/box_room_plan.json"}}, args: [track, --trajectory, "{tmp}/t.json", --controller, nmpc, --out, "{tmp}/no/dir/l.csv"], stderr: "{tmp}/no/dir/l.csv"}
