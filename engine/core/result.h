#pragma once
// Expected failures (a bad file, an unsupported format, no device) travel as Result values that carry
// one human-readable line. The CLI prints that line and exits 2; nothing user-supplied reaches an assert.
// Vulkan-call failures are a different tier (vk/check.h); expected states are enums where they occur.
#include <string>
#include <utility>
#include <variant>

namespace rtr {

struct Error {
  std::string
      message; // one line; starts with "file:line:column: " or "file: $.json.path: " when a file is involved
};

inline Error makeError(std::string message) {
  return Error{std::move(message)};
}

template <class T>
class [[nodiscard]] Result {
public:
  Result(T value) : v_(std::in_place_index<0>, std::move(value)) {}
  Result(Error error) : v_(std::in_place_index<1>, std::move(error)) {}

  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }

  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  T&& value() && { return std::get<0>(std::move(v_)); }
  const Error& error() const { return std::get<1>(v_); }

  T* operator->() { return &value(); }
  const T* operator->() const { return &value(); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }

private:
  std::variant<T, Error> v_;
};

template <>
class [[nodiscard]] Result<void> {
public:
  Result() = default;
  Result(Error error) : error_(std::move(error)), ok_(false) {}

  bool ok() const { return ok_; }
  explicit operator bool() const { return ok_; }
  const Error& error() const { return error_; }

private:
  Error error_;
  bool ok_ = true;
};

} // namespace rtr

// Propagates an error from an expression returning Result<...>; for functions returning Result.
#define RTR_TRY(expr)                                                                                        \
  do {                                                                                                       \
    auto&& rtr_try_result_ = (expr);                                                                         \
    if (!rtr_try_result_.ok()) return rtr_try_result_.error();                                               \
  } while (0)
