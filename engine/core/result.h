#pragma once
// Expected failures travel as Result values that carry one human-readable line and their tier:
//   ErrorTier::BadInput  the request itself is wrong (a bad file, option, shader, an unsupported format,
//                        no usable device). The default: makeError(). The CLI exits 2.
//   ErrorTier::Failed    a valid request the device or host could not satisfy (out of device or host
//                        memory, an allocation over the device's limits, a lost device, a write that
//                        failed mid-way). makeFailure(). The CLI exits 1.
// The CLI prints "rtr <command>: <message>" and maps the tier to the exit code; it never guesses.
// Nothing user-supplied reaches an assert. Vulkan calls that can fail only through a bug abort instead
// (vk/check.h); expected states are enums where they occur.
#include <string>
#include <utility>
#include <variant>

namespace rtr {

enum class ErrorTier : unsigned char {
  BadInput, // the request is wrong: fix the input (exit 2)
  Failed,   // the request is valid but could not be satisfied here and now (exit 1)
};

struct Error {
  std::string
      message; // one line; starts with "file:line:column: " or "file: $.json.path: " when a file is involved
  ErrorTier tier = ErrorTier::BadInput;

  bool failedRequest() const { return tier == ErrorTier::Failed; }
  // The same error (same tier) with `context` put in front of its message, e.g. "texture 'x': ".
  Error prefixed(const std::string& context) const { return Error{context + message, tier}; }
};

// Bad input (the default tier).
inline Error makeError(std::string message) {
  return Error{std::move(message), ErrorTier::BadInput};
}
// A valid request that the device or host cannot satisfy.
inline Error makeFailure(std::string message) {
  return Error{std::move(message), ErrorTier::Failed};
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
