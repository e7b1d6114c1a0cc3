// Every bad input to `rtr render` gives one clear line on stderr naming the problem (and where), exit
// code 2, and leaves no output file. Runs the real CLI binary.
#include "support/paths.h"
#include "support/run_cli.h"

#include <gtest/gtest.h>

namespace rtr::test {
namespace {

const char* kGoodScene = R"({
  "objects": [ { "mesh": { "type": "cube" } } ]
})";

struct BadCase {
  std::string name;
  std::string sceneFile; // file name to create in the scratch dir (empty: none)
  std::string sceneText; // its contents
  std::vector<std::string> extraArgs;
  std::string expectInErr; // a substring the one error line must contain
  std::string input = "";  // scene argument if not the created file
  std::string output = "out.png";
};

void PrintTo(const BadCase& c, std::ostream* os) {
  *os << c.name;
}

class RenderBadInput : public ::testing::TestWithParam<BadCase> {};

TEST_P(RenderBadInput, OneLineExitTwoNoFile) {
  const BadCase& c = GetParam();
  const auto dir = scratchDir("cli", "render-" + c.name);
  std::string input = c.input;
  if (!c.sceneFile.empty()) {
    writeText(dir / c.sceneFile, c.sceneText);
    if (input.empty()) input = (dir / c.sceneFile).string();
  }
  const auto output = c.output.front() == '/' ? std::filesystem::path(c.output) : dir / c.output;
  std::vector<std::string> args = {"render", input, "-o", output.string()};
  args.insert(args.end(), c.extraArgs.begin(), c.extraArgs.end());
  CliRun r = runCli(args);
  EXPECT_EQ(r.exitCode, 2) << r.err;
  EXPECT_EQ(r.errLines(), 1) << r.err;
  EXPECT_NE(r.err.find(c.expectInErr), std::string::npos)
      << "stderr: " << r.err << "expected: " << c.expectInErr;
  EXPECT_FALSE(std::filesystem::exists(output)) << "a failed command must not leave " << output;
  // Nor a temporary file beside it.
  if (std::filesystem::exists(output.parent_path())) {
    for (const auto& e : std::filesystem::directory_iterator(output.parent_path())) {
      EXPECT_NE(e.path().extension(), ".png") << "left behind: " << e.path();
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    Cli, RenderBadInput,
    ::testing::Values(
        BadCase{"missing_file", "", "", {}, "does-not-exist.json", "/nonexistent/does-not-exist.json"},
        BadCase{"json_syntax",
                "bad.json",
                "{\n  \"objects\": [\n    { \"mesh\": { \"type\": \"cube\" } ,, }\n  ]\n}\n",
                {},
                "bad.json:3:"},
        BadCase{"unknown_key",
                "key.json",
                R"({"objects": [{"mesh": {"type": "cube"}, "matrial": "x"}]})",
                {},
                "did you mean 'material'"},
        BadCase{"wrong_type",
                "type.json",
                R"({"objects": [{"mesh": {"type": "sphere", "radius": "big"}}]})",
                {},
                "$.objects[0].mesh.radius"},
        BadCase{"out_of_range",
                "range.json",
                R"({"objects": [{"mesh": {"type": "sphere", "radius": -1}}]})",
                {},
                "$.objects[0].mesh.radius"},
        BadCase{"unknown_material",
                "mat.json",
                R"({"objects": [{"mesh": {"type": "cube"}, "material": "gold"}]})",
                {},
                "gold"},
        BadCase{"width_zero", "ok.json", kGoodScene, {"--width", "0"}, "--width"},
        BadCase{"height_negative", "ok.json", kGoodScene, {"--height", "-5"}, "--height"},
        BadCase{"width_too_large", "ok.json", kGoodScene, {"--width", "100000"}, "out of range"},
        BadCase{
            "samples_2", "ok.json", kGoodScene, {"--samples", "2"}, "2 samples per pixel are not offered"},
        BadCase{
            "samples_8", "ok.json", kGoodScene, {"--samples", "8"}, "8 samples per pixel are not offered"},
        BadCase{"samples_3", "ok.json", kGoodScene, {"--samples", "3"}, "--samples 3"},
        BadCase{"bad_format", "ok.json", kGoodScene, {"--format", "rgb565"}, "--format"},
        BadCase{"bad_clear", "ok.json", kGoodScene, {"--clear", "1,x,0"}, "--clear"},
        BadCase{"camera_out_of_range", "ok.json", kGoodScene, {"--camera", "3"}, "--camera 3"},
        BadCase{"unknown_option", "ok.json", kGoodScene, {"--colour", "red"}, "--colour"},
        BadCase{
            "unwritable_dir", "ok.json", kGoodScene, {}, "/nonexistent-dir", "", "/nonexistent-dir/out.png"},
        BadCase{"unknown_extension", "ok.json", kGoodScene, {}, "out.xyz", "", "out.xyz"},
        BadCase{"unknown_scene_extension", "scene.txt", kGoodScene, {}, "scene.txt"},
        BadCase{
            "gltf_bad_base64",
            "b64.gltf",
            R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":12,"uri":"data:application/octet-stream;base64,@@@notbase64"}]})",
            {},
            "b64.gltf"},
        BadCase{"gltf_missing_buffer",
                "nobuf.gltf",
                R"({"asset":{"version":"2.0"},"buffers":[{"byteLength":36,"uri":"missing.bin"}]})",
                {},
                "nobuf.gltf"},
        BadCase{"gltf_malformed_json", "broken.gltf", R"({"asset":{"version":"2.0"},)", {}, "broken.gltf"},
        // The CPU backend: the same checks with the same words, and its own options.
        BadCase{"cpu_json_syntax",
                "bad.json",
                "{\n  \"objects\": [ ,, ]\n}\n",
                {"--backend", "cpu"},
                "bad.json:2:"},
        BadCase{"cpu_samples_2",
                "ok.json",
                kGoodScene,
                {"--backend", "cpu", "--samples", "2"},
                "2 samples per pixel are not offered"},
        BadCase{"cpu_width_too_large",
                "ok.json",
                kGoodScene,
                {"--backend", "cpu", "--width", "20000"},
                "out of range"},
        BadCase{"cpu_device",
                "ok.json",
                kGoodScene,
                {"--backend", "cpu", "--device", "0"},
                "the cpu backend has none"},
        BadCase{
            "cpu_threads", "ok.json", kGoodScene, {"--backend", "cpu", "--threads", "-2"}, "--threads -2"},
        BadCase{"threads_on_vulkan",
                "ok.json",
                kGoodScene,
                {"--threads", "2"},
                "--threads applies to --backend cpu"},
        BadCase{"bad_backend", "ok.json", kGoodScene, {"--backend", "gpu"}, "--backend gpu"}),
    [](const ::testing::TestParamInfo<BadCase>& i) { return i.param.name; });

} // namespace
} // namespace rtr::test
