// Luster engine: bounds-checked glTF accessor reads (see gltf_accessor.h).
#include "scene/gltf_accessor.h"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace luster::engine::gltf_detail {

namespace {

int componentSize(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return 4;
    default:
      return 0;  // INT and DOUBLE are not valid glTF 2.0 accessor component types
  }
}

int componentCount(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR:
      return 1;
    case TINYGLTF_TYPE_VEC2:
      return 2;
    case TINYGLTF_TYPE_VEC3:
      return 3;
    case TINYGLTF_TYPE_VEC4:
      return 4;
    default:
      return 0;  // matrices never appear in vertex attributes or indices
  }
}

// A validated strided byte range: element e starts at data + e * stride.
struct View {
  const uint8_t* data = nullptr;
  size_t stride = 0;
  size_t count = 0;
};

// Checks that `count` elements of `elemSize` bytes at `offset` with stride `byteStride`
// (0 = tightly packed) fit inside buffer view `bv`, and the view inside its buffer.
// All arithmetic is arranged so it cannot overflow whatever the file says.
bool resolve(const tinygltf::Model& model, int bv, size_t offset, size_t count, size_t elemSize, bool allowStride,
             View& out, std::string& err) {
  if (bv < 0 || static_cast<size_t>(bv) >= model.bufferViews.size()) {
    err = "bufferView " + std::to_string(bv) + " does not exist";
    return false;
  }
  const tinygltf::BufferView& view = model.bufferViews[static_cast<size_t>(bv)];
  if (view.buffer < 0 || static_cast<size_t>(view.buffer) >= model.buffers.size()) {
    err = "bufferView " + std::to_string(bv) + " refers to missing buffer " + std::to_string(view.buffer);
    return false;
  }
  const size_t bufSize = model.buffers[static_cast<size_t>(view.buffer)].data.size();
  if (view.byteOffset > bufSize || view.byteLength > bufSize - view.byteOffset) {
    err = "bufferView " + std::to_string(bv) + " (offset " + std::to_string(view.byteOffset) + ", length " +
          std::to_string(view.byteLength) + ") overruns buffer " + std::to_string(view.buffer) + " of " +
          std::to_string(bufSize) + " bytes";
    return false;
  }
  size_t stride = elemSize;
  if (allowStride && view.byteStride != 0) {
    if (view.byteStride < elemSize || view.byteStride > 252) {
      err = "bufferView " + std::to_string(bv) + " byteStride " + std::to_string(view.byteStride) + " is invalid for " +
            std::to_string(elemSize) + "-byte elements";
      return false;
    }
    stride = view.byteStride;
  }
  if (count > 0) {
    const size_t len = view.byteLength;
    if (offset > len || elemSize > len - offset || (count - 1) > (len - offset - elemSize) / stride) {
      err = std::to_string(count) + " elements of " + std::to_string(elemSize) + " bytes (stride " +
            std::to_string(stride) + ") at offset " + std::to_string(offset) + " overrun bufferView " +
            std::to_string(bv) + " of " + std::to_string(len) + " bytes";
      return false;
    }
  }
  out.data = model.buffers[static_cast<size_t>(view.buffer)].data.data() + view.byteOffset + offset;
  out.stride = stride;
  out.count = count;
  return true;
}

template <typename T>
T load(const uint8_t* p) {
  T v;
  std::memcpy(&v, p, sizeof(T));  // unaligned-safe; glTF data is little-endian like our targets
  return v;
}

float toFloat(const uint8_t* p, int componentType, bool normalized) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT:
      return load<float>(p);
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const float v = static_cast<float>(load<int8_t>(p));
      return normalized ? std::max(v / 127.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const float v = static_cast<float>(load<uint8_t>(p));
      return normalized ? v / 255.0f : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const float v = static_cast<float>(load<int16_t>(p));
      return normalized ? std::max(v / 32767.0f, -1.0f) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const float v = static_cast<float>(load<uint16_t>(p));
      return normalized ? v / 65535.0f : v;
    }
    default: {  // UNSIGNED_INT; normalized is not allowed for it in glTF 2.0
      return static_cast<float>(load<uint32_t>(p));
    }
  }
}

uint32_t toIndex(const uint8_t* p, int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE:
      return load<uint8_t>(p);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT:
      return load<uint16_t>(p);
    default:
      return load<uint32_t>(p);
  }
}

const tinygltf::Accessor* getAccessor(const tinygltf::Model& model, int index, std::string& err) {
  if (index < 0 || static_cast<size_t>(index) >= model.accessors.size()) {
    err = "accessor " + std::to_string(index) + " does not exist (the file has " +
          std::to_string(model.accessors.size()) + ")";
    return nullptr;
  }
  const tinygltf::Accessor& a = model.accessors[static_cast<size_t>(index)];
  if (a.count > kMaxAccessorCount) {
    err = "accessor " + std::to_string(index) + " count " + std::to_string(a.count) + " exceeds the limit of " +
          std::to_string(kMaxAccessorCount);
    return nullptr;
  }
  if (componentSize(a.componentType) == 0) {
    err = "accessor " + std::to_string(index) + " has invalid componentType " + std::to_string(a.componentType);
    return nullptr;
  }
  return &a;
}

// Reads the accessor's raw elements (sparse applied) through `convert(elementPtr, slot)`.
template <typename Fn>
bool forEachElement(const tinygltf::Model& model, int index, const tinygltf::Accessor& a, size_t elemSize, Fn convert,
                    std::string& err) {
  const std::string where = "accessor " + std::to_string(index) + ": ";
  if (a.bufferView >= 0) {
    View v;
    if (!resolve(model, a.bufferView, a.byteOffset, a.count, elemSize, true, v, err)) {
      err = where + err;
      return false;
    }
    for (size_t e = 0; e < v.count; ++e) convert(v.data + e * v.stride, e);
  }
  // Without a buffer view the base values stay the zeros the caller filled in (glTF rule).
  if (!a.sparse.isSparse) return true;
  const auto& sp = a.sparse;
  if (sp.count < 1 || static_cast<size_t>(sp.count) > a.count) {
    err = where + "sparse count " + std::to_string(sp.count) + " is not in [1, " + std::to_string(a.count) + "]";
    return false;
  }
  const int idxSize = componentSize(sp.indices.componentType);
  if (idxSize == 0 || sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_BYTE ||
      sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_SHORT ||
      sp.indices.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT || sp.indices.byteOffset < 0 ||
      sp.values.byteOffset < 0) {
    err = where + "sparse indices have an invalid componentType or offset";
    return false;
  }
  const size_t n = static_cast<size_t>(sp.count);
  View iv, vv;
  if (!resolve(model, sp.indices.bufferView, static_cast<size_t>(sp.indices.byteOffset), n,
               static_cast<size_t>(idxSize), false, iv, err) ||
      !resolve(model, sp.values.bufferView, static_cast<size_t>(sp.values.byteOffset), n, elemSize, false, vv, err)) {
    err = where + "sparse: " + err;
    return false;
  }
  for (size_t k = 0; k < n; ++k) {
    const uint32_t target = toIndex(iv.data + k * iv.stride, sp.indices.componentType);
    if (target >= a.count) {
      err = where + "sparse index " + std::to_string(target) + " >= count " + std::to_string(a.count);
      return false;
    }
    convert(vv.data + k * vv.stride, target);
  }
  return true;
}

}  // namespace

bool accessorCount(const tinygltf::Model& model, int index, size_t& count, std::string& err) {
  const tinygltf::Accessor* a = getAccessor(model, index, err);
  if (!a) return false;
  count = a->count;
  return true;
}

bool readFloats(const tinygltf::Model& model, int index, int components, std::vector<float>& out, std::string& err,
                bool allowNonFinite) {
  const tinygltf::Accessor* a = getAccessor(model, index, err);
  if (!a) return false;
  if (componentCount(a->type) != components) {
    err = "accessor " + std::to_string(index) + " has " + std::to_string(componentCount(a->type)) +
          " components per element, expected " + std::to_string(components);
    return false;
  }
  const int cs = componentSize(a->componentType);
  out.assign(a->count * static_cast<size_t>(components), 0.0f);
  const int ct = a->componentType;
  const bool norm = a->normalized;
  auto convert = [&](const uint8_t* p, size_t e) {
    for (int c = 0; c < components; ++c)
      out[e * static_cast<size_t>(components) + static_cast<size_t>(c)] = toFloat(p + c * cs, ct, norm);
  };
  if (!forEachElement(model, index, *a, static_cast<size_t>(cs) * static_cast<size_t>(components), convert, err))
    return false;
  for (size_t i = 0; i < out.size() && !allowNonFinite; ++i) {
    if (!std::isfinite(out[i])) {
      err = "accessor " + std::to_string(index) + " element " + std::to_string(i / static_cast<size_t>(components)) +
            " is not finite (NaN or infinity)";
      return false;
    }
  }
  return true;
}

bool readIndices(const tinygltf::Model& model, int index, std::vector<uint32_t>& out, std::string& err) {
  const tinygltf::Accessor* a = getAccessor(model, index, err);
  if (!a) return false;
  const int ct = a->componentType;
  if (a->type != TINYGLTF_TYPE_SCALAR ||
      (ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE && ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
       ct != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
    err = "accessor " + std::to_string(index) + " is not a SCALAR unsigned byte/short/int index accessor";
    return false;
  }
  out.assign(a->count, 0u);
  auto convert = [&](const uint8_t* p, size_t e) { out[e] = toIndex(p, ct); };
  return forEachElement(model, index, *a, static_cast<size_t>(componentSize(ct)), convert, err);
}

}  // namespace luster::engine::gltf_detail
