# default (= shape_adaptive): kinodynamic A* front-end + MINCO shape-adaptive optimizer (radius mode: adaptive).
# Table I runs this file and its two siblings with identical settings except the mode.
name: default
mode: adaptive
limits: {max_vel: 2.0, max_acc: 3.0, max_radius_rate: 0.3, max_radius_acc: 1.0}
safety_margin_m: 0.05
body: {n_theta: 16, n_l: 2}
time_budget_s: {frontend: 1.0, optimizer: 1.0, total: 3.0}
retry: {max_retries: 2, weight_factor: 10, widen_margin_on_collision: true}
frontend:
  type: kinodynamic_astar
  params: {}
optimizer:
  type: minco_shape_adaptive
  params:
    samples_per_piece: 16
    piece_length_m: 2.0
    time_weight: 1.0
    sorr_weight: 3.0
    penalty: smoothed_l1
    penalty_epsilon: 0.01
    penalty_epsilon_safety: 0.1
    penalty_epsilon_dynamics: 0.5
    weight_vel: 10000
    weight_acc: 10000
    weight_radius_rate: 10000
    weight_radius_acc: 10000
    weight_radius_range: 100000
    weight_safety: 100000
    weight_bounds: 10000
    lbfgs_memory: 64
    rel_cost_tolerance: 1.0e-4
    past: 3
    max_iterations: 2000
    radius_variable_scale: 0.1
    line_search: backtracking_wolfe
    initial_time_scaling: false
