#include "support/vk_fixture.h"

#include <cstdlib>
#include <sys/stat.h>

namespace rtr::test {

std::unique_ptr<vk::Context> VkTest::ctx_;
std::string VkTest::createError_;

void ensureXdgRuntimeDir() {
  const char* existing = std::getenv("XDG_RUNTIME_DIR");
  if (existing && *existing) return;
  char dir[] = "/tmp/rtr-vktests-XXXXXX";
  if (mkdtemp(dir)) { // mkdtemp creates the directory with mode 0700
    chmod(dir, 0700);
    setenv("XDG_RUNTIME_DIR", dir, 1);
  }
}

void VkTest::SetUpTestSuite() {
  if (ctx_) return;
  ensureXdgRuntimeDir();
  auto c = vk::Context::create({"", true, {}, {}});
  if (!c) {
    createError_ = c.error().message;
    return;
  }
  ctx_ = std::move(*c);
}

void VkTest::TearDownTestSuite() {
  ctx_.reset();
}

void VkTest::SetUp() {
  ASSERT_TRUE(ctx_) << "vk::Context::create with validation failed: " << createError_;
  ASSERT_TRUE(ctx_->validating());
  messagesBefore_ = ctx_->messages().size();
}

void VkTest::TearDown() {
  if (!ctx_) return;
  const auto messages = newMessages();
  EXPECT_TRUE(messages.empty()) << describe(messages);
}

std::vector<std::string> VkTest::newMessages() const {
  auto all = ctx_->messages();
  if (all.size() <= messagesBefore_) return {};
  return {all.begin() + std::ptrdiff_t(messagesBefore_), all.end()};
}

std::string VkTest::describe(const std::vector<std::string>& messages) {
  if (messages.empty()) return "no validation messages";
  return std::to_string(messages.size()) + " validation message(s), first: " + messages.front();
}

} // namespace rtr::test
