#pragma once
// Owning a generated sample: the C types hold raw buffers (sequences) that must be released
// with dds_sample_free. Sample<T> is the one place that does it, so no sample leaks and none
// is freed twice; it is move-only.
#include <algorithm>
#include <cstring>
#include <span>
#include <string_view>
#include <type_traits>

#include <dds/dds.h>

#include "mato/core/error.hpp"
#include "mato/dds/messages.hpp"

namespace mato::dds {

template <Message T> class Sample {
 public:
  static_assert(std::is_trivially_copyable_v<T>, "generated C types are plain structs");

  Sample() { std::memset(&value_, 0, sizeof(T)); }  // empty sequences, zero numbers
  ~Sample() { release(); }
  Sample(Sample&& other) noexcept {
    std::memcpy(&value_, &other.value_, sizeof(T));
    std::memset(&other.value_, 0, sizeof(T));
  }
  Sample& operator=(Sample&& other) noexcept {
    if (this != &other) {
      release();
      std::memcpy(&value_, &other.value_, sizeof(T));
      std::memset(&other.value_, 0, sizeof(T));
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;

  T& get() { return value_; }
  const T& get() const { return value_; }
  T& operator*() { return value_; }
  const T& operator*() const { return value_; }
  T* operator->() { return &value_; }
  const T* operator->() const { return &value_; }

 private:
  void release() { dds_sample_free(&value_, descriptor_of<T>(), DDS_FREE_CONTENTS); }
  T value_;
};

// The elements of a generated sequence (dds_sequence_* struct) as a span.
template <typename Seq> auto elements(Seq& seq) { return std::span(seq._buffer, seq._length); }
template <typename Seq> auto elements(const Seq& seq) {
  return std::span<const std::remove_pointer_t<decltype(seq._buffer)>>(seq._buffer, seq._length);
}

// Sets the length of a generated sequence, keeping the first elements and zeroing new ones.
// Only for sequences of fixed-size elements (all of mato's), which need no per-element free.
template <typename Seq> void resize(Seq& seq, std::uint32_t length) {
  using Element = std::remove_pointer_t<decltype(seq._buffer)>;
  static_assert(std::is_trivially_copyable_v<Element>);
  if (length <= seq._maximum) {
    if (length > seq._length)
      std::memset(seq._buffer + seq._length, 0, (length - seq._length) * sizeof(Element));
    seq._length = length;
    return;
  }
  auto* buffer = static_cast<Element*>(dds_alloc(length * sizeof(Element)));
  if (buffer == nullptr) fail("out of memory for a sequence of {} elements", length);
  std::memset(buffer, 0, length * sizeof(Element));
  if (seq._length > 0) std::memcpy(buffer, seq._buffer, seq._length * sizeof(Element));
  if (seq._release) dds_free(seq._buffer);
  seq._buffer = buffer;
  seq._maximum = length;
  seq._length = length;
  seq._release = true;
}

// Copies text into a bounded IDL string (char[N + 1]); fails rather than truncating.
template <std::size_t N>
void assign(char (&field)[N], std::string_view text, std::string_view field_name = "string") {
  ensure(text.size() < N, "{} '{}' is {} characters, at most {} fit", field_name, text, text.size(),
         N - 1);
  std::memcpy(field, text.data(), text.size());
  std::memset(field + text.size(), 0, N - text.size());
}

// The text of a bounded IDL string (always NUL-terminated within the array when valid).
template <std::size_t N> std::string_view text_of(const char (&field)[N]) {
  return std::string_view(field, strnlen(field, N));
}

}  // namespace mato::dds
