// Validated reading of glTF accessors: every byte range is checked against
// its buffer view and buffer before it is read, so a broken file gives an
// error and never an out-of-bounds read.
#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/scene/gltf_model.hpp"

namespace fovea::scene::gltf {
namespace {

std::size_t componentBytes(int componentType) {
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return 1;
    case TINYGLTF_COMPONENT_TYPE_SHORT:
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return 2;
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT:
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return 4;
    default: return 0;
  }
}

int componentsIn(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return 1;
    case TINYGLTF_TYPE_VEC2: return 2;
    case TINYGLTF_TYPE_VEC3: return 3;
    case TINYGLTF_TYPE_VEC4: return 4;
    case TINYGLTF_TYPE_MAT2: return 4;
    case TINYGLTF_TYPE_MAT3: return 9;
    case TINYGLTF_TYPE_MAT4: return 16;
    default: return 0;
  }
}

const char* typeName(int type) {
  switch (type) {
    case TINYGLTF_TYPE_SCALAR: return "SCALAR";
    case TINYGLTF_TYPE_VEC2: return "VEC2";
    case TINYGLTF_TYPE_VEC3: return "VEC3";
    case TINYGLTF_TYPE_VEC4: return "VEC4";
    case TINYGLTF_TYPE_MAT2: return "MAT2";
    case TINYGLTF_TYPE_MAT3: return "MAT3";
    case TINYGLTF_TYPE_MAT4: return "MAT4";
    default: return "unknown type";
  }
}

// One component as a double, with glTF's normalisation rules for integers.
double readComponent(const unsigned char* p, int componentType, bool normalized) {
  auto load = [p]<class T>(T) {
    T value;
    std::memcpy(&value, p, sizeof value);
    return value;
  };
  switch (componentType) {
    case TINYGLTF_COMPONENT_TYPE_BYTE: {
      const double v = load(std::int8_t{});
      return normalized ? std::max(v / 127.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: {
      const double v = load(std::uint8_t{});
      return normalized ? v / 255.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_SHORT: {
      const double v = load(std::int16_t{});
      return normalized ? std::max(v / 32767.0, -1.0) : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
      const double v = load(std::uint16_t{});
      return normalized ? v / 65535.0 : v;
    }
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return load(std::uint32_t{});
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return load(float{});
    default: return 0.0;
  }
}

// A checked window into a buffer: `count` elements of `elementBytes`,
// `stride` apart, starting at `first`.
struct ByteRange {
  const unsigned char* first = nullptr;
  std::size_t stride = 0;
};

// Checks that buffer view `viewIndex` lies inside its buffer and that
// `count` elements of `elementBytes` at `offset` with the view's stride (or
// tight packing when `allowStride` is false) lie inside the view.
core::Result<ByteRange> checkedRange(const Source& source, const std::string& what, int viewIndex,
                                     std::size_t offset, std::size_t count,
                                     std::size_t elementBytes, bool allowStride) {
  const auto& model = source.model;
  if (viewIndex < 0 || static_cast<std::size_t>(viewIndex) >= model.bufferViews.size()) {
    return core::fail(source.file, ": ", what, ": bufferView ", viewIndex, " does not exist (",
                      model.bufferViews.size(), " buffer views)");
  }
  const tinygltf::BufferView& view = model.bufferViews[viewIndex];
  const std::string viewName = describe("bufferView", viewIndex, view.name);
  if (view.buffer < 0 || static_cast<std::size_t>(view.buffer) >= model.buffers.size()) {
    return core::fail(source.file, ": ", viewName, ": buffer ", view.buffer, " does not exist (",
                      model.buffers.size(), " buffers)");
  }
  const std::size_t bufferBytes = model.buffers[view.buffer].data.size();
  if (view.byteOffset > bufferBytes || view.byteLength > bufferBytes - view.byteOffset) {
    return core::fail(source.file, ": ", viewName, ": bytes ", view.byteOffset, "..",
                      view.byteOffset + view.byteLength, " reach past the end of buffer ",
                      view.buffer, " (", bufferBytes, " bytes)");
  }
  std::size_t stride = elementBytes;
  if (allowStride && view.byteStride != 0) {
    if (view.byteStride < elementBytes) {
      return core::fail(source.file, ": ", what, ": ", viewName, " has byteStride ",
                        view.byteStride, ", smaller than one element (", elementBytes, " bytes)");
    }
    stride = view.byteStride;
  }
  // The last element ends at offset + (count - 1)·stride + elementBytes; the
  // comparison is arranged so that nothing overflows.
  const std::size_t available = view.byteLength;
  const bool fits = offset <= available && elementBytes <= available - offset &&
                    (count <= 1 || (count - 1) <= (available - offset - elementBytes) / stride);
  if (!fits) {
    return core::fail(source.file, ": ", what, ": ", count, " elements of ", elementBytes,
                      " bytes, stride ", stride, ", from byte ", offset, " reach past the end of ",
                      viewName, " (", available, " bytes)");
  }
  return ByteRange{model.buffers[view.buffer].data.data() + view.byteOffset + offset, stride};
}

struct AccessorLayout {
  std::size_t components = 0;
  std::size_t componentSize = 0;
};

core::Result<AccessorLayout> checkAccessorHeader(const Source& source, int index, int expectedType,
                                                 const std::string& usage, std::string& what) {
  const auto& model = source.model;
  if (index < 0 || static_cast<std::size_t>(index) >= model.accessors.size()) {
    return core::fail(source.file, ": ", usage, ": accessor ", index, " does not exist (",
                      model.accessors.size(), " accessors)");
  }
  const tinygltf::Accessor& accessor = model.accessors[index];
  what = usage + ": " + describe("accessor", index, accessor.name);
  if (expectedType >= 0 && accessor.type != expectedType) {
    return core::fail(source.file, ": ", what, ": type ", typeName(accessor.type), ", expected ",
                      typeName(expectedType));
  }
  AccessorLayout layout;
  layout.components = static_cast<std::size_t>(componentsIn(accessor.type));
  layout.componentSize = componentBytes(accessor.componentType);
  if (layout.components == 0 || layout.componentSize == 0) {
    return core::fail(source.file, ": ", what, ": unsupported componentType ",
                      accessor.componentType, " or type ", accessor.type);
  }
  if (accessor.count == 0) return core::fail(source.file, ": ", what, ": count is 0");
  // Checked before the values are allocated: an accessor without a
  // bufferView (zeros, then sparse) is not bounded by the file's size.
  if (accessor.count > kMaxAccessorElements) {
    return core::fail(source.file, ": ", what, ": declares ", accessor.count,
                      " elements; fovea accepts at most ", kMaxAccessorElements,
                      " per accessor (2^24)");
  }
  return layout;
}

// Applies a sparse accessor's substitutions to `values` (count × components).
template <class T>
core::Result<void> applySparse(const Source& source, const tinygltf::Accessor& accessor,
                               const std::string& what, std::size_t components,
                               std::vector<T>& values, T (*convert)(double)) {
  const auto& sparse = accessor.sparse;
  if (sparse.count <= 0 || static_cast<std::size_t>(sparse.count) > accessor.count) {
    return core::fail(source.file, ": ", what, ": sparse count ", sparse.count, ", expected 1..",
                      accessor.count);
  }
  const auto count = static_cast<std::size_t>(sparse.count);
  const int indexType = sparse.indices.componentType;
  if (indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
      indexType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
    return core::fail(source.file, ": ", what, ": sparse indices componentType ", indexType,
                      ", expected unsigned byte, short or int");
  }
  const std::size_t indexBytes = componentBytes(indexType);
  auto indices = checkedRange(source, what + " sparse indices", sparse.indices.bufferView,
                              static_cast<std::size_t>(std::max(sparse.indices.byteOffset, 0)),
                              count, indexBytes, false);
  if (!indices) return std::unexpected(indices.error());
  const std::size_t componentSize = componentBytes(accessor.componentType);
  auto sparseValues = checkedRange(source, what + " sparse values", sparse.values.bufferView,
                                   static_cast<std::size_t>(std::max(sparse.values.byteOffset, 0)),
                                   count, components * componentSize, false);
  if (!sparseValues) return std::unexpected(sparseValues.error());
  for (std::size_t i = 0; i < count; ++i) {
    const auto target =
        static_cast<std::size_t>(readComponent(indices->first + i * indexBytes, indexType, false));
    if (target >= accessor.count) {
      return core::fail(source.file, ": ", what, ": sparse index ", i, " is ", target,
                        ", past the accessor's count ", accessor.count);
    }
    const unsigned char* element = sparseValues->first + i * sparseValues->stride;
    for (std::size_t c = 0; c < components; ++c) {
      values[target * components + c] = convert(
          readComponent(element + c * componentSize, accessor.componentType, accessor.normalized));
    }
  }
  return {};
}

// Reads the whole accessor, converting each component with `convert`.
template <class T>
core::Result<std::vector<T>> readAccessor(const Source& source, int index, int expectedType,
                                          const std::string& usage, T (*convert)(double)) {
  std::string what;
  auto layout = checkAccessorHeader(source, index, expectedType, usage, what);
  if (!layout) return std::unexpected(layout.error());
  const tinygltf::Accessor& accessor = source.model.accessors[index];
  // The byte range is checked before the values are allocated.
  core::Result<ByteRange> range = ByteRange{};
  if (accessor.bufferView >= 0) {
    range = checkedRange(source, what, accessor.bufferView, accessor.byteOffset, accessor.count,
                         layout->components * layout->componentSize, true);
    if (!range) return std::unexpected(range.error());
  }
  // The spec: without a bufferView the values are zeros (then usually sparse).
  std::vector<T> values(accessor.count * layout->components, convert(0.0));
  if (accessor.bufferView >= 0) {
    for (std::size_t i = 0; i < accessor.count; ++i) {
      const unsigned char* element = range->first + i * range->stride;
      for (std::size_t c = 0; c < layout->components; ++c) {
        values[i * layout->components + c] = convert(readComponent(
            element + c * layout->componentSize, accessor.componentType, accessor.normalized));
      }
    }
  }
  if (accessor.sparse.isSparse) {
    if (auto applied = applySparse(source, accessor, what, layout->components, values, convert);
        !applied) {
      return std::unexpected(applied.error());
    }
  }
  return values;
}

float toFloat(double v) { return static_cast<float>(v); }
std::uint32_t toIndex(double v) { return static_cast<std::uint32_t>(v); }

}  // namespace

core::Result<std::vector<float>> readFloats(const Source& source, int index, int expectedType,
                                            const std::string& usage) {
  return readAccessor<float>(source, index, expectedType, usage, toFloat);
}

core::Result<std::vector<std::uint32_t>> readIndices(const Source& source, int index,
                                                     const std::string& usage) {
  if (index >= 0 && static_cast<std::size_t>(index) < source.model.accessors.size()) {
    const tinygltf::Accessor& accessor = source.model.accessors[index];
    const int type = accessor.componentType;
    if (type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
        type != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT) {
      return core::fail(source.file, ": ", usage, ": ", describe("accessor", index, accessor.name),
                        ": index componentType ", type,
                        ", expected unsigned byte (5121), short "
                        "(5123) or int (5125)");
    }
    if (accessor.normalized) {
      return core::fail(source.file, ": ", usage, ": ", describe("accessor", index, accessor.name),
                        ": indices must not be normalized");
    }
  }
  return readAccessor<std::uint32_t>(source, index, TINYGLTF_TYPE_SCALAR, usage, toIndex);
}

}  // namespace fovea::scene::gltf
