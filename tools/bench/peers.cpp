// luster-bench: the field's baselines as methods (role "peer"; engine/stereo/peer_reproject.h) and
// the ratio that compares Luster with them. Kept apart from run.cpp so that the method list and the
// report only gain one call each.
#include "bench.h"

#include <cmath>
#include <limits>

namespace luster::bench {

void addPeerMethods(const Options& o, std::vector<MethodSpec>& list) {
  // Each is compared with the reference of its highlight model: on-surface peers and the identity
  // (whose specular is the centre view's, on the surface) against two-view-on-surface, the
  // microdisparity peer against two-view-microdisparity. All four are cheap: --quick keeps them.
  struct Peer {
    const char* name;
    engine::Method method;
    SpecularMode specular;
    const char* reference;
  };
  const Peer peers[] = {
      {"identity", engine::Method::Identity, SpecularMode::OnSurface, "two-view-on-surface"},
      {"peer-cryengine", engine::Method::PeerCryEngine, SpecularMode::OnSurface, "two-view-on-surface"},
      {"peer-cryengine-microdisparity", engine::Method::PeerCryEngine, SpecularMode::Microdisparity,
       "two-view-microdisparity"},
      {"peer-insomniac16", engine::Method::PeerInsomniac16, SpecularMode::OnSurface, "two-view-on-surface"},
  };
  for (const Peer& p : peers) {
    MethodSpec s;
    s.name = p.name;
    s.method = p.method;
    s.settings.rig = o.rig;
    s.settings.specular = p.specular;
    s.reference = p.reference;
    s.role = "peer";
    list.push_back(s);
  }
}

namespace {

double regionPsnr(const ErrorSummary& e, const std::string& region) {
  if (region.empty()) return e.psnr;
  for (const auto& [name, value] : e.regionPsnr) {
    if (name == region) return value;
  }
  return std::numeric_limits<double>::quiet_NaN();
}

}  // namespace

double exactGainOverCryengineDb(const Report& r, const std::string& region) {
  const MethodResult* exact = nullptr;
  const MethodResult* cry = nullptr;
  for (const MethodResult& m : r.methods) {
    if (m.spec.name == "dibr-exact-on-surface") exact = &m;
    if (m.spec.name == "peer-cryengine") cry = &m;
  }
  // Both are compared with two-view-on-surface, so the PSNR difference is a like-for-like gain.
  if (!exact || !cry || exact->error.reference != cry->error.reference) return std::numeric_limits<double>::quiet_NaN();
  return regionPsnr(exact->error, region) - regionPsnr(cry->error, region);
}

}  // namespace luster::bench
