#pragma once
/// @file Result.h
/// @brief A value-or-error return type for operations that can fail on bad input.

#include <optional>
#include <string>
#include <utility>
#include <variant>

namespace btv {

/// @brief The error half of a Result: a human-readable message that names the operation and the
/// input.
struct Error {
  std::string message;
};

/// @brief Holds either a value of type T or an Error.
///
/// Usage:
/// @code
///   Result<Volume> r = readVolume(path);
///   if (!r) { std::cerr << r.error().message; return 1; }
///   Volume v = std::move(r).value();
/// @endcode
template <typename T> class [[nodiscard]] Result {
public:
  Result(T value) : m_data(std::move(value)) {}     // NOLINT(google-explicit-constructor)
  Result(Error error) : m_data(std::move(error)) {} // NOLINT(google-explicit-constructor)

  [[nodiscard]] bool ok() const { return std::holds_alternative<T>(m_data); }
  explicit operator bool() const { return ok(); }

  [[nodiscard]] T &value() & { return std::get<T>(m_data); }
  [[nodiscard]] const T &value() const & { return std::get<T>(m_data); }
  [[nodiscard]] T &&value() && { return std::get<T>(std::move(m_data)); }
  [[nodiscard]] const Error &error() const { return std::get<Error>(m_data); }

  T *operator->() { return &value(); }
  const T *operator->() const { return &value(); }

private:
  std::variant<T, Error> m_data;
};

/// @brief Result of an operation that yields no value.
struct Ok {};
using Status = Result<Ok>;

inline Error makeError(std::string message) {
  return Error{std::move(message)};
}

} // namespace btv
