// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
//
// A small `nonstd::expected<T, E>`: the subset of the expected-lite API that
// BehaviorTree.CPP 4.x programs use (BT::Expected<T> is expected<T, std::string>).
// Written for Canopy; it keeps the names so that user code compiles unchanged.
#pragma once

#include <new>
#include <stdexcept>
#include <type_traits>
#include <utility>

namespace nonstd {

/// The error side of an expected. Constructed with make_unexpected().
template <typename E>
class unexpected_type {
 public:
  unexpected_type() = delete;
  constexpr explicit unexpected_type(const E& error) : error_(error) {}
  constexpr explicit unexpected_type(E&& error) : error_(std::move(error)) {}
  template <typename G, typename = std::enable_if_t<std::is_constructible_v<E, G&&>>>
  constexpr explicit unexpected_type(G&& error) : error_(std::forward<G>(error)) {}

  constexpr const E& value() const& { return error_; }
  constexpr E& value() & { return error_; }
  constexpr E&& value() && { return std::move(error_); }
  constexpr const E& error() const& { return error_; }
  constexpr E& error() & { return error_; }

 private:
  E error_;
};

template <typename E>
using unexpected = unexpected_type<E>;

/// Builds an unexpected_type holding `error` (decayed).
template <typename E>
constexpr unexpected_type<std::decay_t<E>> make_unexpected(E&& error) {
  return unexpected_type<std::decay_t<E>>(std::forward<E>(error));
}

template <typename E = void>
class bad_expected_access;  // bad_expected_access<> is the void base, as in expected-lite

/// The base of every bad_expected_access<E>, so that a handler can catch them
/// all without naming the error type (expected-lite and std::expected have
/// it). A std::logic_error, and so a std::exception, as a handler of either
/// expects.
template <>
class bad_expected_access<void> : public std::logic_error {
 public:
  bad_expected_access() : std::logic_error("bad_expected_access") {}
};

/// Thrown by expected::value() when it holds an error.
template <typename E>
class bad_expected_access : public bad_expected_access<void> {
 public:
  using error_type = E;

  explicit bad_expected_access(E error) : error_(std::move(error)) {}
  const E& error() const& { return error_; }
  E& error() & { return error_; }
  E&& error() && { return std::move(error_); }

 private:
  E error_;
};

/// Tag: construct an expected holding an error built from the arguments.
struct unexpect_t {
  explicit unexpect_t() = default;
};
inline constexpr unexpect_t unexpect{};

template <typename T, typename E>
class expected;

namespace detail_expected {
template <typename T>
struct is_unexpected : std::false_type {};
template <typename G>
struct is_unexpected<unexpected_type<G>> : std::true_type {};
template <typename T>
struct is_expected : std::false_type {};
template <typename U, typename G>
struct is_expected<expected<U, G>> : std::true_type {};
}  // namespace detail_expected

/// Holds either a value of type T or an error of type E. Not thread-safe.
template <typename T, typename E>
class expected {
 public:
  using value_type = T;
  using error_type = E;

  template <typename U = T, typename = std::enable_if_t<std::is_default_constructible_v<U>>>
  expected() : has_value_(true) {
    new (&value_) T();
  }
  expected(const T& value) : has_value_(true) { new (&value_) T(value); }
  expected(T&& value) : has_value_(true) { new (&value_) T(std::move(value)); }

  template <typename U,
            typename = std::enable_if_t<
                std::is_constructible_v<T, U&&> &&
                !std::is_same_v<std::decay_t<U>, expected> &&
                !std::is_same_v<std::decay_t<U>, T> &&
                !std::is_same_v<std::decay_t<U>, std::in_place_t> &&
                !std::is_same_v<std::decay_t<U>, unexpect_t> &&
                !detail_expected::is_unexpected<std::decay_t<U>>::value>,
            typename = void>
  expected(U&& value) : has_value_(true) {
    new (&value_) T(std::forward<U>(value));
  }

  template <typename G, typename = std::enable_if_t<std::is_constructible_v<E, const G&>>>
  expected(const unexpected_type<G>& error) : has_value_(false) {
    new (&error_) E(error.value());
  }
  template <typename... Args>
  explicit expected(unexpect_t, Args&&... args) : has_value_(false) {
    new (&error_) E(std::forward<Args>(args)...);
  }
  template <typename G, typename = std::enable_if_t<std::is_constructible_v<E, G&&>>>
  expected(unexpected_type<G>&& error) : has_value_(false) {
    new (&error_) E(std::move(error).value());
  }

  // Converting from expected<U, G>.
  template <typename U, typename G,
            typename = std::enable_if_t<!std::is_same_v<expected<U, G>, expected> &&
                                        std::is_constructible_v<T, const U&> &&
                                        std::is_constructible_v<E, const G&>>>
  expected(const expected<U, G>& other) : has_value_(other.has_value()) {
    if (has_value_) {
      new (&value_) T(*other);
    } else {
      new (&error_) E(other.error());
    }
  }

  expected(const expected& other) : has_value_(other.has_value_) {
    if (has_value_) {
      new (&value_) T(other.value_);
    } else {
      new (&error_) E(other.error_);
    }
  }
  expected(expected&& other) noexcept(std::is_nothrow_move_constructible_v<T> &&
                                      std::is_nothrow_move_constructible_v<E>)
      : has_value_(other.has_value_) {
    if (has_value_) {
      new (&value_) T(std::move(other.value_));
    } else {
      new (&error_) E(std::move(other.error_));
    }
  }

  expected& operator=(const expected& other) {
    if (this != &other) {
      expected tmp(other);
      destroy();
      constructFrom(std::move(tmp));
    }
    return *this;
  }
  expected& operator=(expected&& other) noexcept(std::is_nothrow_move_constructible_v<T> &&
                                                 std::is_nothrow_move_constructible_v<E>) {
    if (this != &other) {
      destroy();
      constructFrom(std::move(other));
    }
    return *this;
  }
  // By value: one function for lvalues and rvalues. The error is converted
  // before the current content is destroyed, so a throwing conversion leaves
  // this object as it was.
  template <typename G>
  expected& operator=(unexpected_type<G> error) {
    E converted(std::move(error).value());
    destroy();
    new (&error_) E(std::move(converted));
    has_value_ = false;
    return *this;
  }
  // Not for an unexpected_type: a T that can be built from anything (BT::Any,
  // std::any) would otherwise take the error as its value.
  template <typename U,
            typename = std::enable_if_t<
                std::is_constructible_v<T, U&&> &&
                !std::is_same_v<std::decay_t<U>, expected> &&
                !std::is_same_v<std::decay_t<U>, unexpect_t> &&
                !detail_expected::is_unexpected<std::decay_t<U>>::value>>
  expected& operator=(U&& value) {
    T tmp(std::forward<U>(value));
    destroy();
    new (&value_) T(std::move(tmp));
    has_value_ = true;
    return *this;
  }

  ~expected() { destroy(); }

  constexpr bool has_value() const noexcept { return has_value_; }
  constexpr explicit operator bool() const noexcept { return has_value_; }

  /// The value; throws bad_expected_access<E> when this holds an error.
  T& value() & {
    check();
    return value_;
  }
  const T& value() const& {
    check();
    return value_;
  }
  T&& value() && {
    check();
    return std::move(value_);
  }

  const E& error() const& { return error_; }
  E& error() & { return error_; }
  E&& error() && { return std::move(error_); }

  T& operator*() & { return value_; }
  const T& operator*() const& { return value_; }
  T&& operator*() && { return std::move(value_); }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }

  template <typename U>
  T value_or(U&& fallback) const& {
    return has_value_ ? value_ : static_cast<T>(std::forward<U>(fallback));
  }
  template <typename U>
  T value_or(U&& fallback) && {
    return has_value_ ? std::move(value_) : static_cast<T>(std::forward<U>(fallback));
  }

  unexpected_type<E> get_unexpected() const { return unexpected_type<E>(error_); }

  /// Replaces the content with a value built from `args`.
  template <typename... Args>
  T& emplace(Args&&... args) {
    // Built before the content is destroyed: a throwing constructor leaves
    // this object as it was (as the converting assignment does).
    T made(std::forward<Args>(args)...);
    destroy();
    new (&value_) T(std::move(made));
    has_value_ = true;
    return value_;
  }

  /// Exchanges the contents (expected-lite's member; std::swap works too).
  void swap(expected& other) {
    if (this == &other) {
      return;
    }
    expected kept(std::move(other));
    other = std::move(*this);
    *this = std::move(kept);
  }

 private:
  void check() const {
    if (!has_value_) {
      throw bad_expected_access<E>(error_);
    }
  }
  void destroy() noexcept {
    if (has_value_) {
      value_.~T();
    } else {
      error_.~E();
    }
  }
  void constructFrom(expected&& other) {
    has_value_ = other.has_value_;
    if (has_value_) {
      new (&value_) T(std::move(other.value_));
    } else {
      new (&error_) E(std::move(other.error_));
    }
  }

  union {
    T value_;
    E error_;
  };
  bool has_value_;
};

template <typename T, typename E>
bool operator==(const expected<T, E>& a, const expected<T, E>& b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  return a.has_value() ? *a == *b : a.error() == b.error();
}
template <typename T, typename E>
bool operator!=(const expected<T, E>& a, const expected<T, E>& b) {
  return !(a == b);
}

/// Holds either nothing (success) or an error of type E.
template <typename E>
class expected<void, E> {
 public:
  using value_type = void;
  using error_type = E;

  expected() : has_value_(true) {}
  template <typename G, typename = std::enable_if_t<std::is_constructible_v<E, const G&>>>
  expected(const unexpected_type<G>& error) : has_value_(false) {
    new (&error_) E(error.value());
  }
  template <typename G, typename = std::enable_if_t<std::is_constructible_v<E, G&&>>>
  expected(unexpected_type<G>&& error) : has_value_(false) {
    new (&error_) E(std::move(error).value());
  }
  template <typename... Args>
  explicit expected(unexpect_t, Args&&... args) : has_value_(false) {
    new (&error_) E(std::forward<Args>(args)...);
  }
  expected(const expected& other) : has_value_(other.has_value_) {
    if (!has_value_) {
      new (&error_) E(other.error_);
    }
  }
  expected(expected&& other) noexcept(std::is_nothrow_move_constructible_v<E>)
      : has_value_(other.has_value_) {
    if (!has_value_) {
      new (&error_) E(std::move(other.error_));
    }
  }
  // If building the error throws, this object stays a success (has_value_
  // is only cleared once the error exists).
  expected& operator=(const expected& other) {
    if (this != &other) {
      assignFrom(other);
    }
    return *this;
  }
  expected& operator=(expected&& other) noexcept(std::is_nothrow_move_constructible_v<E> &&
                                                 std::is_nothrow_move_assignable_v<E>) {
    if (this != &other) {
      assignFrom(std::move(other));
    }
    return *this;
  }
  ~expected() { destroy(); }

  constexpr bool has_value() const noexcept { return has_value_; }
  constexpr explicit operator bool() const noexcept { return has_value_; }
  /// Throws bad_expected_access<E> when this holds an error.
  void value() const {
    if (!has_value_) {
      throw bad_expected_access<E>(error_);
    }
  }
  void operator*() const noexcept {}
  const E& error() const& { return error_; }
  E& error() & { return error_; }
  E&& error() && { return std::move(error_); }
  unexpected_type<E> get_unexpected() const { return unexpected_type<E>(error_); }
  /// Makes this a success.
  void emplace() {
    destroy();
    has_value_ = true;
  }
  /// Exchanges the contents.
  void swap(expected& other) {
    if (this == &other) {
      return;
    }
    expected kept(std::move(other));
    other = std::move(*this);
    *this = std::move(kept);
  }

 private:
  void destroy() noexcept {
    if (!has_value_) {
      error_.~E();
    }
  }
  // The copy and the move assignment; `Other` is `const expected&` or
  // `expected`, and the error is copied or moved accordingly.
  template <typename Other>
  void assignFrom(Other&& other) {
    if (other.has_value_) {
      destroy();
      has_value_ = true;
    } else if (!has_value_) {
      error_ = std::forward<Other>(other).error_;
    } else {
      new (&error_) E(std::forward<Other>(other).error_);
      has_value_ = false;
    }
  }

  union {
    char none_;
    E error_;
  };
  bool has_value_;
};

template <typename E>
bool operator==(const expected<void, E>& a, const expected<void, E>& b) {
  if (a.has_value() != b.has_value()) {
    return false;
  }
  return a.has_value() || a.error() == b.error();
}
template <typename E>
bool operator!=(const expected<void, E>& a, const expected<void, E>& b) {
  return !(a == b);
}

// An expected against a value: equal when it holds an equal value.
template <typename T, typename E, typename U,
          typename = std::enable_if_t<!detail_expected::is_expected<U>::value &&
                                      !detail_expected::is_unexpected<U>::value &&
                                      !std::is_base_of_v<expected<T, E>, U>>>
bool operator==(const expected<T, E>& a, const U& value) {
  return a.has_value() && *a == value;
}
template <typename T, typename E, typename U,
          typename = std::enable_if_t<!detail_expected::is_expected<U>::value &&
                                      !detail_expected::is_unexpected<U>::value &&
                                      !std::is_base_of_v<expected<T, E>, U>>>
bool operator==(const U& value, const expected<T, E>& a) {
  return a == value;
}
template <typename T, typename E, typename U,
          typename = std::enable_if_t<!detail_expected::is_expected<U>::value &&
                                      !detail_expected::is_unexpected<U>::value &&
                                      !std::is_base_of_v<expected<T, E>, U>>>
bool operator!=(const expected<T, E>& a, const U& value) {
  return !(a == value);
}
template <typename T, typename E, typename U,
          typename = std::enable_if_t<!detail_expected::is_expected<U>::value &&
                                      !detail_expected::is_unexpected<U>::value &&
                                      !std::is_base_of_v<expected<T, E>, U>>>
bool operator!=(const U& value, const expected<T, E>& a) {
  return !(a == value);
}

// An expected against an error: equal when it holds an equal error.
template <typename T, typename E, typename G>
bool operator==(const expected<T, E>& a, const unexpected_type<G>& error) {
  return !a.has_value() && a.error() == error.value();
}
template <typename T, typename E, typename G>
bool operator==(const unexpected_type<G>& error, const expected<T, E>& a) {
  return a == error;
}
template <typename T, typename E, typename G>
bool operator!=(const expected<T, E>& a, const unexpected_type<G>& error) {
  return !(a == error);
}
template <typename T, typename E, typename G>
bool operator!=(const unexpected_type<G>& error, const expected<T, E>& a) {
  return !(a == error);
}

}  // namespace nonstd
