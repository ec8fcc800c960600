# Shape-adaptive pipeline with the OMPL front-end "ompl_lazyprmstar" on R^3 x [r_min, r_max]
# (path length + radius regularisation objective, simplified, trapezoidal time allocation).
# Any OMPL parameter of the planner may be given under frontend.params by its OMPL name.
name: ompl_lazyprmstar
mode: adaptive
limits: {max_vel: 2.0, max_acc: 3.0, max_radius_rate: 0.3, max_radius_acc: 1.0}
safety_margin_m: 0.05
body: {n_theta: 16, n_l: 2}
time_budget_s: {frontend: 1.0, optimizer: 1.0, total: 3.0}
retry: {max_retries: 2, weight_factor: 10, widen_margin_on_collision: true}
frontend:
  type: ompl_lazyprmstar
  params:
    radius_weight: 20.0
# Same optimizer section as shape_adaptive.yaml.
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
