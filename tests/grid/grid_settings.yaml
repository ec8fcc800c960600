# Settings of the plan grid (test_plan_grid.cpp): every registered front-end x every registered
# optimizer x every scene preset (tests/factory/presets.h, small sizes) x every radius mode runs
# through runPlanPipeline with the pipeline below. A plugin not named under frontend_params /
# optimizer_params runs with its defaults ({}), so a new plugin is in the grid without an edit here;
# if its defaults stop it by the clock only, the grid says so and asks for a work limit here.
#
# Reproducibility: the time budgets are only safety caps, far above what a run needs on a loaded
# 2-core machine; every run is ended by work limits instead (A* node pool, OMPL state-check and
# roadmap limits, the optimizer's tolerance and iteration cap), so the same build gives the same
# result and the reference metrics can be compared tightly.
seed: 1
# Radius of the `fixed` mode on scenes without a grasp radius (grasp_transport uses its own, 0.15 m):
# between r_min and r_max, too large for the 0.40 m gaps of narrow_gaps with the 0.05 m margin.
fixed_radius_m: 0.17
# The pipeline YAML of every combination; `mode`, `fixed_radius_m`, `frontend` and `optimizer`
# are filled in per combination.
pipeline:
  limits: {max_vel: 2.0, max_acc: 3.0, max_radius_rate: 0.3, max_radius_acc: 1.0}
  safety_margin_m: 0.05
  body: {n_theta: 16, n_l: 2}
  # Safety caps only: the slowest run (ompl_sst on grasp_transport, about 2 s of CPU) took more
  # than 15 s of wall time on this 2-core machine under a parallel build, so the caps are far
  # above that. A run they stop ends in `timeout`, which the grid rejects as not reproducible.
  time_budget_s: {frontend: 120.0, optimizer: 60.0, total: 300.0}
# Keys replaced in `pipeline` for one scene preset. grasp_transport is post-grasp planning as in
# configs/pipelines/grasp_transport.yaml: payload in the collision model, a margin below the
# scene's 4 cm per-side slack, the shipped transport limits.
scene_pipeline:
  grasp_transport:
    limits: {max_vel: 1.0, max_acc: 2.0, max_radius_rate: 0.3, max_radius_acc: 1.0}
    safety_margin_m: 0.02
    body: {n_theta: 24, n_l: 2, payload: true, payload_spacing_m: 0.04}
# Work limits per front-end (their defaults stop anytime planners by the clock only).
frontend_params:
  kinodynamic_astar: {max_nodes: 20000}
  ompl_rrtconnect: {max_state_checks: 20000}
  ompl_rrtstar: {max_state_checks: 60000}
  ompl_informed_rrtstar: {max_state_checks: 60000}
  ompl_bitstar: {max_state_checks: 20000}
  ompl_prmstar: {roadmap_samples: 400, max_state_checks: 20000}
  ompl_lazyprmstar: {roadmap_samples: 400, max_state_checks: 20000}
  ompl_fmt: {max_state_checks: 20000}
  ompl_sst: {max_state_checks: 100000}
optimizer_params:
  minco_shape_adaptive: {max_iterations: 500}
