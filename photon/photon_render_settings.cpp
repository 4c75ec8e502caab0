#include "photon/photon_render_settings.hpp"

namespace gspm {

const SettingDescriptions& photonSettingDescriptions() {
  static const SettingDescriptions all{
      settingRow<&PhotonRenderSettings::indirect>(
          "indirect", "photon",
          "photon integrator's indirect light: photons, single-bounce (gather direct light at the "
          "hits, no photon pass) or none (direct + caustics only)"),
      settingRow<&PhotonRenderSettings::photons>("photons", "photon", settings::kPhotons,
                                                 "photons emitted for the global map"),
      settingRow<&PhotonRenderSettings::causticPhotons>(
          "caustic_photons", "photon", settings::kPhotons, "photons emitted for the caustic map"),
      settingRow<&PhotonRenderSettings::k>("k", "photon", settings::kK,
                                           "photons per density estimate (k nearest)"),
      settingRow<&PhotonRenderSettings::maxRadius>(
          "max_radius", "photon",
          "largest photon search radius in scene units (0 = 5% of the scene's diagonal)"),
  };
  return all;
}

}  // namespace gspm
