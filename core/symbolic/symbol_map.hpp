#pragma once
// A map keyed by SymbolId, stored densely: symbol ids are small consecutive
// integers, and the hash maps this replaces became the slowest part of
// building models of 1e5 equations (random memory access per lookup).
#include <cstdint>
#include <vector>

#include "core/symbolic/expr.hpp"

namespace causeway::symbolic {

template <class T>
class SymbolMap {
 public:
  const T* find(SymbolId s) const {
    return s < present_.size() && present_[s] ? &values_[s] : nullptr;
  }
  T* find(SymbolId s) { return s < present_.size() && present_[s] ? &values_[s] : nullptr; }
  bool contains(SymbolId s) const { return s < present_.size() && present_[s]; }
  // Inserts (default-constructed) when absent.
  T& operator[](SymbolId s) {
    if (s >= present_.size()) {
      present_.resize(s + 1 + s / 2, 0);
      values_.resize(present_.size());
    }
    if (!present_[s]) {
      present_[s] = 1;
      ++count_;
    }
    return values_[s];
  }
  // Keeps an existing value; returns whether it inserted.
  bool emplace(SymbolId s, T value) {
    if (contains(s)) return false;
    (*this)[s] = std::move(value);
    return true;
  }
  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }

 private:
  std::vector<T> values_;
  std::vector<std::uint8_t> present_;
  std::size_t count_ = 0;
};

}  // namespace causeway::symbolic
