#include "core/stage_timings.h"

namespace morphplan {

std::vector<std::pair<std::string, double>> StageTimings::entries() const {
  return {{"read", readS},
          {"octree", octreeS},
          {"field", fieldS},
          {"fcl_tree", fclTreeS},
          {"reachability", reachabilityS},
          {"frontend", frontendS},
          {"optimizer", optimizerS},
          {"verification", verificationS},
          {"write", writeS},
          {"total", totalS}};
}

bool StageTimings::set(const std::string& name, double seconds) {
  double* slots[] = {&readS,     &octreeS,    &fieldS,        &fclTreeS, &reachabilityS,
                     &frontendS, &optimizerS, &verificationS, &writeS,   &totalS};
  const auto names = entries();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i].first == name) {
      *slots[i] = seconds;
      return true;
    }
  return false;
}

}  // namespace morphplan
