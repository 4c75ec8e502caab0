#include "gather/gather_settings.hpp"

namespace gspm {

const SettingDescriptions& gatherSettingDescriptions() {
  static const SettingDescriptions all{
      settingRow<&GatherSettings::method>(
          "gather", "gather",
          "final gather: projection (gradient space, default), rays (Embree, same directions) or "
          "none (read the global photon map directly)"),
      settingRow<&GatherSettings::samples>(
          "samples", "gather",
          "gather sample set, e.g. geodesic:2113 or geodesic:n=33 (checked by the sample-set "
          "factory)"),
  };
  return all;
}

}  // namespace gspm
