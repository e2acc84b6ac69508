// Luster engine (internal to the glTF loader): the loading context and the conversion of glTF
// meshes (their primitives) into Scene meshes.
#pragma once

#include "scene/scene.h"

#include <tiny_gltf.h>

#include <map>
#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

/// State of one loadGltf call, shared by the mesh and the node conversion.
struct LoadCtx {
  const tinygltf::Model& model;
  Scene& scene;
  std::vector<std::string>* warnings;
  std::vector<std::vector<int>> meshPrims;  ///< glTF mesh -> scene meshes, filled on first use
  std::vector<bool> meshDone;
  std::vector<bool> nodeSeen;
  std::map<std::string, bool> warnedOnce;
  size_t triangles = 0, drawn = 0;
  size_t droppedPrimitives = 0;  ///< not TRIANGLES

  void warn(const std::string& w) {
    if (warnings) warnings->push_back(w);
  }
  void warnOnce(const std::string& key, const std::string& w) {
    if (!warnedOnce[key]) warn(w);
    warnedOnce[key] = true;
  }
};

/// Converts glTF mesh `index` once (later calls return at once): one Scene mesh per TRIANGLES
/// primitive, recorded in c.meshPrims[index]. Other primitive modes are dropped with a warning.
/// False with `err` naming the mesh, primitive and accessor at fault.
bool convertMesh(LoadCtx& c, int index, std::string& err);

}  // namespace luster::engine::gltf_detail
