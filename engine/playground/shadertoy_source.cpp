#include "playground/shadertoy_source.h"

#include "playground/user_uniforms.h"

#include <fstream>
#include <sstream>

namespace rtr::playground {

namespace {

// The block's member order is ShadertoyBlock's (shadertoy_uniforms.h); keep them in step.
const char* const kBlock = R"(layout(set = 0, binding = 0, std140) uniform ShadertoyInputs {
  vec3 iResolution;
  float iTime;
  vec4 iMouse;
  vec4 iDate;
  float iTimeDelta;
  int iFrame;
  float iFrameRate;
  float iSampleRate;
  float iChannelTime[4];
  vec3 iChannelResolution[4];
};
)";

const char* const kMain = R"(#define iGlobalTime iTime
#define texture2D texture
layout(location = 0) out vec4 rtr_imageColor;
void mainImage(out vec4 fragColor, in vec2 fragCoord);
void main() {
  vec4 color = vec4(0.0);
  mainImage(color, vec2(gl_FragCoord.x, iResolution.y - gl_FragCoord.y));
  rtr_imageColor = vec4(color.rgb, 1.0);
}
)";

} // namespace

std::string shadertoyPreamble(const PassOptions& options) {
  std::string text = kBlock;
  for (int c = 0; c < 4; ++c)
    text += "layout(set = 0, binding = " + std::to_string(kFirstChannelBinding + c) + ") uniform " +
            (options.cube[c] ? "samplerCube" : "sampler2D") + " iChannel" + std::to_string(c) + ";\n";
  text += kMain;
  // After main(): the common file may use nothing main() needs, and main() only needs the prototype.
  if (!options.common.empty())
    text += "#include \"" + std::filesystem::absolute(options.common).lexically_normal().string() + "\"\n";
  return text;
}

const std::string& shadertoyPreamble() {
  static const std::string text = shadertoyPreamble(PassOptions{});
  return text;
}

const std::string& fullscreenVertexSource() {
  // One triangle covering the viewport: clip (-1,-1), (3,-1), (-1,3).
  static const std::string text = R"(#version 450
void main() {
  vec2 p = vec2(float((gl_VertexIndex << 1) & 2), float(gl_VertexIndex & 2));
  gl_Position = vec4(p * 2.0 - 1.0, 0.0, 1.0);
}
)";
  return text;
}

ShadertoyCompile compileShadertoy(const std::string& source, const std::string& fileName,
                                  const PassOptions& passOptions) {
  ShadertoyCompile out;
  out.fileName = fileName;
  out.source = source;
  shader::CompileOptions options;
  options.stage = shader::Stage::Fragment;
  options.fileName = fileName;
  options.preamble = shadertoyPreamble(passOptions);
  options.relaxedUniforms = userUniformBlock(); // loose user uniforms -> set 0, kUserUniformBinding
  out.compilation = shader::compileGlslDetailed(source, options);
  return out;
}

ShadertoyCompile compileShadertoyFile(const std::filesystem::path& path, const PassOptions& options) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  if (in) text << in.rdbuf();
  if (!in || in.bad()) {
    ShadertoyCompile out;
    out.fileName = path.string();
    out.compilation.errors.push_back({path.string(), 0, 0, "error", "cannot read the file", {}});
    return out;
  }
  return compileShadertoy(text.str(), path.string(), options);
}

} // namespace rtr::playground
