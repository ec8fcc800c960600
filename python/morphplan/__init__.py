"""morphplan: shape-adaptive planning and control for a ring-shaped morphing quadrotor.

A thin binding over the C++ libraries (see docs/PYTHON.md):

    import morphplan as mp
    scene = mp.generate_scene("narrow_gaps", seed=1)       # or mp.load_scene("scene.yaml")
    mp.check(scene, [2.0, 5.0, 1.5], 0.17).verdict           # 'free' or 'collision'
    clearance, collision = mp.clearance(scene, positions, radii)
    result = mp.plan(scene, "configs/pipelines/shape_adaptive.yaml")
    flown = mp.track(result, "nmpc_enhanced")
    mp.plugins()["controllers"]

Errors are morphplan.InputError (a ValueError) and morphplan.NoSolutionError (a RuntimeError),
with the same one-line message the command line prints after "error: ".
"""

from ._morphplan import (  # noqa: F401
    CheckResult,
    InputError,
    NoSolutionError,
    Payload,
    PlanResult,
    Scene,
    TrackResult,
    check,
    clearance,
    collision_bench,
    describe,
    generate_scene,
    load_scene,
    plan,
    plugins,
    scene_presets,
    track,
)

__all__ = [
    "CheckResult", "InputError", "NoSolutionError", "Payload", "PlanResult", "Scene", "TrackResult",
    "check", "clearance", "collision_bench", "describe", "generate_scene", "load_scene", "plan",
    "plugins", "scene_presets", "track",
]
