// Luster engine (internal to the glTF loader): bounds-checked accessor reads.
//
// tinygltf parses the JSON but does not check that an accessor's bytes lie inside its buffer
// view and buffer; these readers do, before a single byte is read, so a malformed file is
// refused with a message instead of reading out of bounds.
#pragma once

#include <tiny_gltf.h>

#include <cstdint>
#include <string>
#include <vector>

namespace luster::engine::gltf_detail {

/// Largest element count accepted for one accessor (also bounds zero-filled accessors
/// that have no buffer view, whose size the file alone decides).
/// 2^24 = 16 M elements: the triangle limit's worth of vertices, so that a few bytes of JSON
/// cannot make the loader allocate gigabytes before the triangle limit is checked.
constexpr size_t kMaxAccessorCount = size_t(1) << 24;

/// Reads accessor `index` as `components` floats per element into out (count * components).
/// The accessor's type must have exactly `components` components. Integer components are
/// converted as glTF says: normalized ones to [0,1] / [-1,1], others as plain values
/// (KHR_mesh_quantization). Sparse substitution is applied. Non-finite floats are refused
/// unless allowNonFinite (for attributes the loader can repair, e.g. NORMAL).
/// On failure returns false and sets err to a description without the accessor's context.
bool readFloats(const tinygltf::Model& model, int index, int components, std::vector<float>& out, std::string& err,
                bool allowNonFinite = false);

/// Reads a SCALAR unsigned-integer accessor (indices).
bool readIndices(const tinygltf::Model& model, int index, std::vector<uint32_t>& out, std::string& err);

/// The element count of accessor `index`, or false when the index is out of range.
bool accessorCount(const tinygltf::Model& model, int index, size_t& count, std::string& err);

}  // namespace luster::engine::gltf_detail
