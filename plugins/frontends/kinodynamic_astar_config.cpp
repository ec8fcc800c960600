#include "plugins/frontends/kinodynamic_astar_config.h"

#include "core/errors.h"

namespace morphplan {

KinodynamicAStarConfig KinodynamicAStarConfig::fromParams(const Params& params) {
  KinodynamicAStarConfig c;
  c.minTau = params.getPositive("min_tau", c.minTau);
  c.maxTau = params.getPositive("max_tau", c.maxTau);
  c.tauLevels = params.getInt("tau_levels", c.tauLevels, 1, 20);
  c.initMaxTau = params.getPositive("init_max_tau", c.initMaxTau);
  c.accLevels = params.getInt("acc_levels", c.accLevels, 2, 11);
  c.radiusAccLevels = params.getInt("radius_acc_levels", c.radiusAccLevels, 1, 11);
  c.radiusLevels = params.getInt("radius_levels", c.radiusLevels, 0, 21);
  c.wTime = params.getPositive("w_time", c.wTime);
  c.radiusWeight = params.getPositive("radius_weight", c.radiusWeight, true);
  c.lambdaHeu = params.getPositive("lambda_heu", c.lambdaHeu, true);
  c.resolution = params.getPositive("resolution_m", c.resolution);
  c.radiusResolution = params.getPositive("radius_resolution_m", c.radiusResolution);
  c.checkNum = params.getInt("check_num", c.checkNum, 2, 100);
  c.maxNodes = params.getInt("max_nodes", c.maxNodes, 1, 50000000);
  c.lazyCollision = params.getBool("lazy_collision", c.lazyCollision);
  c.shotDistance = params.getPositive("shot_distance_m", c.shotDistance, true);
  c.outputDt = params.getPositive("output_dt", c.outputDt);
  c.guideHeuristic = params.getBool("guide_heuristic", c.guideHeuristic);
  c.guideResolution = params.getPositive("guide_resolution_m", c.guideResolution);
  c.guideTolerance = params.getPositive("guide_tolerance_m", c.guideTolerance, true);
  c.guideRadiusPenalty = params.getBool("guide_radius_penalty", c.guideRadiusPenalty);
  c.guideAfterExpansions = params.getInt("guide_after_expansions", c.guideAfterExpansions, 0, 50000000);
  c.guideAfterExpansionsFixedSize =
      params.getInt("guide_after_expansions_fixed_size", c.guideAfterExpansionsFixedSize, 0, 50000000);
  c.guideRepairs = params.getInt("guide_repairs", c.guideRepairs, 0, 100);
  c.guideRepairAfterExpansions =
      params.getInt("guide_repair_after_expansions", c.guideRepairAfterExpansions, 0, 50000000);
  c.passages = params.getBool("passages", c.passages);
  c.passageShotDistance = params.getPositive("passage_shot_distance_m", c.passageShotDistance);
  c.passageSpeedFraction = params.getPositive("passage_speed_fraction", c.passageSpeedFraction);
  if (c.passageSpeedFraction > 1.0)
    throw InputError(params.context() + ".passage_speed_fraction", "must not exceed 1");
  c.passageAttempts = params.getInt("passage_attempts", c.passageAttempts, 0, 100000);
  if (c.minTau > c.maxTau) throw InputError(params.context() + ".min_tau", "must not exceed max_tau");
  return c;
}

}  // namespace morphplan
