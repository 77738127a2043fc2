// Copyright (c) 2026 The Content_aware_resizing_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
#include "report.h"

#include <CGAL/Content_aware_resizing_3/model_io.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace CGAL {
namespace Content_aware_resizing_3 {
namespace cli {

Json::Json(double v) : m_kind(Kind::literal) {
  if (!std::isfinite(v)) {
    m_literal = "null";  // JSON has no inf or nan
    return;
  }
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  m_literal = buffer;
}

Json::Json(const std::string& s) : m_kind(Kind::literal) {
  m_literal = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') m_literal += '\\';
    if (static_cast<unsigned char>(c) < 0x20) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\u%04x", c);
      m_literal += buffer;
      continue;
    }
    m_literal += c;
  }
  m_literal += '"';
}

Json::Json(const Vec3& v) : m_kind(Kind::array) {
  for (double x : v) m_items.emplace_back(x);
}

Json Json::object() {
  Json j;
  j.m_kind = Kind::object;
  return j;
}

Json& Json::set(const std::string& key, Json value) {
  for (std::size_t i = 0; i < m_keys.size(); ++i)
    if (m_keys[i] == key) {
      m_items[i] = std::move(value);
      return *this;
    }
  m_keys.push_back(key);
  m_items.push_back(std::move(value));
  return *this;
}

std::string Json::dump(int indent) const {
  const std::string pad(std::size_t(indent) + 2, ' '), close(std::size_t(indent), ' ');
  switch (m_kind) {
    case Kind::null: return "null";
    case Kind::literal: return m_literal;
    case Kind::array: {
      std::string s = "[";
      for (std::size_t i = 0; i < m_items.size(); ++i)
        s += (i ? ", " : "") + m_items[i].dump(indent);
      return s + "]";
    }
    case Kind::object: {
      std::string s = "{\n";
      for (std::size_t i = 0; i < m_items.size(); ++i)
        s += pad + Json(m_keys[i]).dump() + ": " + m_items[i].dump(indent + 2) +
             (i + 1 < m_items.size() ? ",\n" : "\n");
      return s + close + "}";
    }
  }
  return "null";
}

void write_text_file(const std::string& path, const std::string& text) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary = target.parent_path() / (".tmp-" + target.filename().string() + "-" +
                                                     std::to_string(::getpid()));
  bool written = false;
  {
    std::ofstream out(temporary);
    out << text;
    written = bool(out);
  }
  replace_with_temporary(temporary.string(), path, written);
}

}  // namespace cli
}  // namespace Content_aware_resizing_3
}  // namespace CGAL
