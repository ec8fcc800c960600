# grasp_transport: post-grasp planning. Radius held at the grasp radius (the grasp_transport scene
# is generated for 0.15 m), the payload box in the collision model (body.payload), and a safety
# margin below the scene's 4 cm per-side gap slack.
name: grasp_transport
mode: fixed
fixed_radius_m: 0.15
limits: {max_vel: 1.0, max_acc: 2.0, max_radius_rate: 0.3, max_radius_acc: 1.0}
safety_margin_m: 0.02
body: {n_theta: 24, n_l: 2, payload: true, payload_spacing_m: 0.04}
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
