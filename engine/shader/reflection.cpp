#include "shader/reflection.h"

#include "shader/glslang_reflection.h"

#include <algorithm>
#include <glslang/Include/Types.h>
#include <glslang/MachineIndependent/localintermediate.h>
#include <glslang/Public/ShaderLang.h>

namespace rtr::shader {
namespace {

using glslang::TType;

ScalarType scalarOf(glslang::TBasicType t) {
  switch (t) {
  case glslang::EbtFloat:
    return ScalarType::Float;
  case glslang::EbtDouble:
    return ScalarType::Double;
  case glslang::EbtFloat16:
    return ScalarType::Float16;
  case glslang::EbtInt:
    return ScalarType::Int;
  case glslang::EbtUint:
    return ScalarType::UInt;
  case glslang::EbtInt64:
    return ScalarType::Int64;
  case glslang::EbtUint64:
    return ScalarType::UInt64;
  case glslang::EbtBool:
    return ScalarType::Bool;
  default:
    return ScalarType::Other;
  }
}

// The GLSL spelling of a non-array type: "float", "ivec3", "mat4", "dmat2x3", "sampler2D", "struct L".
std::string glslName(const TType& t) {
  const ScalarType s = scalarOf(t.getBasicType());
  static constexpr const char* kScalar[] = {"float", "double",  "float16_t", "int",
                                            "uint",  "int64_t", "uint64_t",  "bool"};
  static constexpr const char* kVecPrefix[] = {"", "d", "f16", "i", "u", "i64", "u64", "b"};
  if (t.getBasicType() == glslang::EbtSampler) return std::string(t.getSampler().getString().c_str());
  if (t.isStruct()) return "struct " + std::string(t.getTypeName().c_str());
  if (s == ScalarType::Other) return std::string(t.getBasicTypeString().c_str());
  const int i = int(s);
  if (t.isMatrix()) {
    const std::string prefix = s == ScalarType::Double ? "dmat" : s == ScalarType::Float16 ? "f16mat" : "mat";
    const int c = t.getMatrixCols(), r = t.getMatrixRows();
    return prefix + std::to_string(c) + (c == r ? "" : "x" + std::to_string(r));
  }
  if (t.isVector()) return std::string(kVecPrefix[i]) + "vec" + std::to_string(t.getVectorSize());
  return kScalar[i];
}

ValueType valueTypeOf(const TType& t) {
  ValueType v;
  v.scalar = scalarOf(t.getBasicType());
  v.components = uint8_t(t.isMatrix() ? t.getMatrixRows() : t.getVectorSize());
  v.columns = uint8_t(t.isMatrix() ? t.getMatrixCols() : 1);
  v.glsl = glslName(t);
  return v;
}

uint32_t arraySizeOf(const TType& t) {
  return t.isSizedArray() ? uint32_t(t.getCumulativeArraySize()) : 0u;
}

uint32_t setOf(const TType& t) {
  return t.getQualifier().hasSet() ? t.getQualifier().layoutSet : 0u;
}
uint32_t bindingOf(const TType& t) {
  return t.getQualifier().hasBinding() ? t.getQualifier().layoutBinding : 0u;
}

// Byte size of one non-array member under the block's packing rules (std140, std430, scalar).
uint32_t elementSize(const TType& t, glslang::TLayoutPacking packing, bool rowMajor) {
  int size = 0, stride = 0;
  if (packing == glslang::ElpScalar)
    glslang::TIntermediate::getScalarAlignment(t, size, stride, rowMajor);
  else
    glslang::TIntermediate::getBaseAlignment(t, size, stride, packing, rowMajor);
  return uint32_t(std::max(size, 0));
}

BlockMember memberOf(const glslang::TObjectReflection& r, const Block& block, const TType& blockType) {
  BlockMember m;
  m.name = r.name;
  if (m.name.rfind(block.name + ".", 0) == 0) m.name.erase(0, block.name.size() + 1);
  m.offset = uint32_t(std::max(r.offset, 0));
  const TType& t = *r.getType();
  const glslang::TLayoutMatrix own = t.getQualifier().layoutMatrix;
  m.rowMajor =
      (own != glslang::ElmNone ? own : blockType.getQualifier().layoutMatrix) == glslang::ElmRowMajor;
  m.runtimeArray = t.isUnsizedArray();
  m.arraySize = arraySizeOf(t);
  if (t.isArray()) {
    m.arrayStride = uint32_t(std::max(r.arrayStride, 0));
    m.size = m.arrayStride * m.arraySize;
    TType element(t, 0); // pool-allocated in the program's pool, alive while we reflect
    m.type = valueTypeOf(element);
  } else {
    m.size = elementSize(t, blockType.getQualifier().layoutPacking, m.rowMajor);
    m.type = valueTypeOf(t);
  }
  return m;
}

Block blockOf(const glslang::TObjectReflection& r) {
  Block b;
  b.name = r.name;
  b.set = setOf(*r.getType());
  b.binding = bindingOf(*r.getType());
  b.size = uint32_t(std::max(r.size, 0));
  return b;
}

ResourceKind kindOf(const TType& t) {
  if (t.getBasicType() == glslang::EbtAccStruct) return ResourceKind::AccelerationStructure;
  if (t.getBasicType() != glslang::EbtSampler) return ResourceKind::Other;
  const glslang::TSampler& s = t.getSampler();
  if (s.isSubpass()) return ResourceKind::InputAttachment;
  if (s.isPureSampler()) return ResourceKind::Sampler;
  if (s.isImageClass()) return s.isBuffer() ? ResourceKind::StorageTexelBuffer : ResourceKind::StorageImage;
  if (s.isBuffer()) return ResourceKind::UniformTexelBuffer;
  return s.isCombined() ? ResourceKind::CombinedImageSampler : ResourceKind::SampledImage;
}

StageVariable stageVariableOf(const glslang::TObjectReflection& r) {
  StageVariable v;
  v.name = r.name;
  const TType& t = *r.getType();
  v.location = t.getQualifier().hasLocation() ? int(t.getQualifier().layoutLocation) : -1;
  v.arraySize = arraySizeOf(t);
  v.type = t.isArray() ? valueTypeOf(TType(t, 0)) : valueTypeOf(t);
  return v;
}

bool isBuiltIn(const glslang::TObjectReflection& r) {
  return r.getType()->isBuiltIn() || r.name.rfind("gl_", 0) == 0;
}

template <class T>
void sortBySetBinding(std::vector<T>& v) {
  std::stable_sort(v.begin(), v.end(), [](const T& a, const T& b) {
    return a.set != b.set ? a.set < b.set : a.binding < b.binding;
  });
}

void sortByLocation(std::vector<StageVariable>& v) {
  std::stable_sort(v.begin(), v.end(),
                   [](const StageVariable& a, const StageVariable& b) { return a.location < b.location; });
}

} // namespace

const Block* Reflection::findUniformBlock(std::string_view name) const {
  for (const Block& b : uniformBlocks)
    if (b.name == name) return &b;
  return nullptr;
}

const Resource* Reflection::findResource(std::string_view name) const {
  for (const Resource& r : resources)
    if (r.name == name) return &r;
  return nullptr;
}

const BlockMember* findMember(const Block& block, std::string_view name) {
  for (const BlockMember& m : block.members)
    if (m.name == name) return &m;
  return nullptr;
}

std::string_view resourceKindName(ResourceKind kind) {
  static constexpr std::string_view kNames[] = {
      "combined image sampler", "sampled image",          "sampler",
      "storage image",          "uniform texel buffer",   "storage texel buffer",
      "input attachment",       "acceleration structure", "other"};
  static_assert(std::size(kNames) == size_t(ResourceKind::Other) + 1);
  return kNames[size_t(kind)];
}

namespace detail {

bool reflectProgram(glslang::TProgram& program, Stage stage, Reflection& out) {
  // All block members (not only the ones the code reads): effect parameters and sliders need every one.
  // IntermediateIO: inputs of stages other than vertex (and outputs of stages other than fragment) too.
  const int options = EShReflectionAllBlockVariables | EShReflectionSeparateBuffers |
                      EShReflectionAllIOVariables | EShReflectionIntermediateIO;
  if (!program.buildReflection(options)) return false;
  out = Reflection{};

  // Uniform blocks: index i of getUniformBlock is what getUniform(j).index refers to.
  std::vector<std::pair<Block, bool>> blocks; // (block, isPushConstant)
  for (int i = 0; i < program.getNumUniformBlocks(); ++i) {
    const glslang::TObjectReflection& r = program.getUniformBlock(i);
    blocks.emplace_back(r.getType() ? blockOf(r) : Block{r.name},
                        r.getType() && r.getType()->getQualifier().isPushConstant());
  }
  for (int i = 0; i < program.getNumUniformVariables(); ++i) {
    const glslang::TObjectReflection& u = program.getUniform(i);
    if (!u.getType()) continue;
    if (u.index >= 0 && u.index < int(blocks.size())) {
      const TType* blockType = program.getUniformBlock(u.index).getType();
      Block& block = blocks[size_t(u.index)].first;
      if (blockType) block.members.push_back(memberOf(u, block, *blockType));
    } else if (u.index < 0) {
      const TType& t = *u.getType();
      out.resources.push_back({u.name, setOf(t), bindingOf(t), arraySizeOf(t), kindOf(t),
                               t.isArray() ? valueTypeOf(TType(t, 0)) : valueTypeOf(t)});
    }
  }
  for (auto& [block, isPush] : blocks) {
    if (isPush)
      out.pushConstants = std::move(block);
    else
      out.uniformBlocks.push_back(std::move(block));
  }

  for (int i = 0; i < program.getNumBufferBlocks(); ++i) {
    const glslang::TObjectReflection& r = program.getBufferBlock(i);
    out.storageBlocks.push_back(r.getType() ? blockOf(r) : Block{r.name});
  }
  for (int i = 0; i < program.getNumBufferVariables(); ++i) {
    const glslang::TObjectReflection& v = program.getBufferVariable(i);
    if (!v.getType() || v.index < 0 || v.index >= int(out.storageBlocks.size())) continue;
    const glslang::TObjectReflection& blockRef = program.getBufferBlock(v.index);
    if (!blockRef.getType()) continue;
    Block& block = out.storageBlocks[size_t(v.index)];
    block.members.push_back(memberOf(v, block, *blockRef.getType()));
  }

  for (int i = 0; i < program.getNumPipeInputs(); ++i) {
    const glslang::TObjectReflection& r = program.getPipeInput(i);
    if (r.getType() && !isBuiltIn(r)) out.inputs.push_back(stageVariableOf(r));
  }
  for (int i = 0; i < program.getNumPipeOutputs(); ++i) {
    const glslang::TObjectReflection& r = program.getPipeOutput(i);
    if (r.getType() && !isBuiltIn(r)) out.outputs.push_back(stageVariableOf(r));
  }
  if (stage == Stage::Compute)
    for (int d = 0; d < 3; ++d) out.localSize[size_t(d)] = program.getLocalSize(d);

  sortBySetBinding(out.uniformBlocks);
  sortBySetBinding(out.storageBlocks);
  sortBySetBinding(out.resources);
  sortByLocation(out.inputs);
  sortByLocation(out.outputs);
  return true;
}

} // namespace detail
} // namespace rtr::shader
