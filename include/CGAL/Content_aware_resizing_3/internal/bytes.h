// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// Plain values and arrays as bytes, and a hash of bytes: for what is kept
// on disk (car_resize --cache, the factorisations of `Resizing_solver`).

#ifndef CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_BYTES_H
#define CGAL_CONTENT_AWARE_RESIZING_3_INTERNAL_BYTES_H

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace internal {

// A 64-bit hash in MurmurHash3's manner: 8-byte words, each mixed in, the
// tail as one short word, and the final avalanche. Bytes added in several
// calls hash as their concatenation does.
class Hash64 {
 public:
  void add(const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    if (m_pending_size > 0) {  // complete the word an earlier call began
      const std::size_t take = std::min(size, 8 - m_pending_size);
      std::memcpy(m_pending + m_pending_size, bytes, take);
      m_pending_size += take;
      bytes += take;
      size -= take;
      if (m_pending_size < 8) return;
      m_hash = mixed(m_hash, word(m_pending));
      m_pending_size = 0;
    }
    for (; size >= 8; bytes += 8, size -= 8) m_hash = mixed(m_hash, word(bytes));
    std::memcpy(m_pending, bytes, size);
    m_pending_size = size;
  }
  void add(const std::string& s) {
    const std::uint64_t size = s.size();
    add(&size, sizeof size);  // so that "ab","c" and "a","bc" differ
    add(s.data(), s.size());
  }
  std::uint64_t value() const {
    std::uint64_t h = m_hash;
    if (m_pending_size > 0) {
      unsigned char tail[8] = {};
      std::memcpy(tail, m_pending, m_pending_size);
      h = mixed(h, word(tail) ^ (std::uint64_t(m_pending_size) << 56));
    }
    h ^= h >> 33;
    h *= 0xff51afd7ed558ccdULL;
    h ^= h >> 33;
    h *= 0xc4ceb9fe1a85ec53ULL;
    return h ^ (h >> 33);
  }

 private:
  static std::uint64_t rotl(std::uint64_t x, int r) { return (x << r) | (x >> (64 - r)); }
  static std::uint64_t word(const unsigned char* bytes) {
    std::uint64_t w;
    std::memcpy(&w, bytes, 8);
    return w;
  }
  static std::uint64_t mixed(std::uint64_t hash, std::uint64_t w) {
    w = rotl(w * 0x87c37b91114253d5ULL, 31) * 0x4cf5ad432745937fULL;
    return rotl(hash ^ w, 27) * 5 + 0x52dce729;
  }
  std::uint64_t m_hash = 0x9e3779b97f4a7c15ULL;
  unsigned char m_pending[8] = {};
  std::size_t m_pending_size = 0;
};

class Writer {
 public:
  template <class T>
  void value(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    m_bytes.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  template <class T>
  void values(const std::vector<T>& v) {
    value(std::uint64_t(v.size()));
    if (!v.empty()) m_bytes.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
  /// `n` values from `data`, after their count
  template <class T>
  void array(const T* data, std::size_t n) {
    static_assert(std::is_trivially_copyable_v<T>);
    value(std::uint64_t(n));
    if (n) m_bytes.append(reinterpret_cast<const char*>(data), sizeof(T) * n);
  }
  void text(std::string_view s) { array(s.data(), s.size()); }
  void reserve(std::size_t bytes) { m_bytes.reserve(bytes); }
  const std::string& bytes() const { return m_bytes; }
  std::string take() { return std::move(m_bytes); }

 private:
  std::string m_bytes;
};

// Reads what Writer wrote; any count beyond the bytes left fails the read
// instead of allocating.
class Reader {
 public:
  /// reads bytes[begin, end)
  Reader(std::string_view bytes, std::size_t begin, std::size_t end)
      : m_bytes(bytes), m_at(begin), m_end(end) {}
  template <class T>
  bool value(T& v) {
    if (m_end - m_at < sizeof v) return false;
    std::memcpy(&v, m_bytes.data() + m_at, sizeof v);
    m_at += sizeof v;
    return true;
  }
  template <class T>
  bool values(std::vector<T>& v) {
    std::uint64_t n = 0;
    if (!value(n) || n > (m_end - m_at) / sizeof(T)) return false;
    v.resize(std::size_t(n));
    if (n) std::memcpy(v.data(), m_bytes.data() + m_at, sizeof(T) * n);
    m_at += sizeof(T) * n;
    return true;
  }
  /// what `Writer::array(data, n)` wrote, into `data`; fails unless it holds
  /// exactly `n` values
  template <class T>
  bool array(T* data, std::size_t n) {
    std::uint64_t count = 0;
    if (!value(count) || count != n || n > (m_end - m_at) / sizeof(T)) return false;
    if (n) std::memcpy(data, m_bytes.data() + m_at, sizeof(T) * n);
    m_at += sizeof(T) * n;
    return true;
  }
  /// what `Writer::text()` wrote, as a view of the bytes read
  bool text(std::string_view& s) {
    std::uint64_t n = 0;
    if (!value(n) || n > m_end - m_at) return false;
    s = m_bytes.substr(m_at, std::size_t(n));
    m_at += std::size_t(n);
    return true;
  }
  bool text(std::string& s) {
    std::string_view view;
    if (!text(view)) return false;
    s.assign(view);
    return true;
  }
  bool at_end() const { return m_at == m_end; }

 private:
  std::string_view m_bytes;
  std::size_t m_at, m_end;
};

}  // namespace internal
}  // namespace Content_aware_resizing_3
}  // namespace CGAL

#endif
