#include "playground/live_shader.h"

#include "playground/diagnostic_print.h"
#include "playground/shadertoy_source.h"

#include <cstdio>

namespace rtr::playground {
namespace {

// How long the worker sleeps in one wait when nothing happens (it is woken at once on stop).
constexpr std::chrono::milliseconds kIdleWait{500};

} // namespace

BuildFunction shadertoyBuild(const std::filesystem::path& path) {
  return [path] {
    auto compiled = std::make_shared<ShadertoyCompile>(compileShadertoyFile(path));
    Build b;
    b.ok = compiled->ok();
    const auto& c = compiled->compilation;
    b.messages = printDiagnostics(b.ok ? c.spirv.warnings : c.errors, compiled->fileName, compiled->source);
    b.watched.push_back(path);
    b.watched.insert(b.watched.end(), c.spirv.includedFiles.begin(), c.spirv.includedFiles.end());
    b.value = std::move(compiled);
    return b;
  };
}

Result<std::unique_ptr<LiveShader>> LiveShader::start(BuildFunction build, const LiveShaderOptions& options) {
  std::unique_ptr<LiveShader> live(new LiveShader());
  live->build_ = std::move(build);
  live->options_ = options;
  auto watcher = FileWatcher::create({options.debounce});
  if (!watcher) return watcher.error();
  live->watcher_ = std::move(*watcher);
  Build first = live->build_();
  RTR_TRY(live->watcher_->setFiles(first.watched));
  live->publish(std::move(first));
  live->worker_ = std::thread([p = live.get()] { p->run(); });
  return live;
}

LiveShader::~LiveShader() {
  stop_ = true;
  if (watcher_) watcher_->interrupt();
  if (worker_.joinable()) worker_.join();
}

void LiveShader::publish(Build b) {
  if (options_.printToStderr && !b.messages.empty()) {
    std::fputs(b.messages.c_str(), stderr);
    std::fflush(stderr);
  }
  std::lock_guard lock(mutex_);
  latest_.generation += 1;
  latest_.ok = b.ok;
  latest_.messages = std::move(b.messages);
  latest_.value = std::move(b.value);
  latest_.finished = std::chrono::steady_clock::now();
  published_.notify_all();
}

void LiveShader::run() {
  while (!stop_) {
    if (!watcher_->wait(kIdleWait) || stop_) continue;
    Build b = build_();
    // A file that cannot be watched (its directory vanished) keeps the previous set; the build's own
    // messages already say what is missing.
    if (auto w = watcher_->setFiles(b.watched); !w && b.ok)
      b.messages += "warning: " + w.error().message + "\n";
    publish(std::move(b));
  }
}

std::optional<LiveShader::Update> LiveShader::poll() {
  std::lock_guard lock(mutex_);
  if (latest_.generation == returned_) return std::nullopt;
  returned_ = latest_.generation;
  return latest_;
}

std::optional<LiveShader::Update> LiveShader::waitForUpdate(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  if (!published_.wait_for(lock, timeout, [&] { return latest_.generation != returned_; }))
    return std::nullopt;
  returned_ = latest_.generation;
  return latest_;
}

std::string LiveShader::errors() const {
  std::lock_guard lock(mutex_);
  return latest_.ok ? std::string() : latest_.messages;
}

uint64_t LiveShader::generation() const {
  std::lock_guard lock(mutex_);
  return latest_.generation;
}

} // namespace rtr::playground
