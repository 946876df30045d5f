#pragma once
// The elements of an array, either held in a vector of its own or borrowed
// from memory that outlives it: a compiled design model read in place from
// its mapped file (design_model.h) lends its trees and triangles this way.
// Copying its bytes was most of a load: the copy lands in fresh pages, which
// the kernel zeroes and faults in one at a time, where the mapped file's
// pages are already in the page cache (docs/model.md, docs/pipeline.md).
// Read-only: what is built at run time is built as a vector and handed
// over.
//
// Copies and moves keep the meaning: an owning array copies its vector and
// views the copy, a borrowing one copies the view. Whoever makes a borrowing
// array keeps the memory alive for as long as the array and its copies live.

#include <cstddef>
#include <span>
#include <utility>
#include <vector>

namespace pam {

template <class T>
class MappedArray {
 public:
  MappedArray() = default;
  // Takes the vector over (implicit: a built array is passed where a
  // MappedArray is expected).
  MappedArray(std::vector<T> owned) : owned_(std::move(owned)), data_(owned_.data()), size_(owned_.size()) {}
  static MappedArray borrowed(const T* data, std::size_t size) {
    MappedArray a;
    a.data_ = data;
    a.size_ = size;
    a.borrowing_ = true;
    return a;
  }

  MappedArray(const MappedArray& other) { *this = other; }
  MappedArray(MappedArray&& other) noexcept { *this = std::move(other); }
  MappedArray& operator=(const MappedArray& other) {
    if (this == &other) return *this;
    owned_ = other.owned_;
    borrowing_ = other.borrowing_;
    data_ = borrowing_ ? other.data_ : owned_.data();
    size_ = other.size_;
    return *this;
  }
  MappedArray& operator=(MappedArray&& other) noexcept {
    if (this == &other) return *this;
    owned_ = std::move(other.owned_);
    borrowing_ = other.borrowing_;
    data_ = borrowing_ ? other.data_ : owned_.data();
    size_ = other.size_;
    other.owned_.clear();
    other.data_ = nullptr;
    other.size_ = 0;
    other.borrowing_ = false;
    return *this;
  }

  bool borrowing() const { return borrowing_; }
  std::size_t size() const { return size_; }
  bool empty() const { return size_ == 0; }
  const T* data() const { return data_; }
  const T& operator[](std::size_t i) const { return data_[i]; }
  const T& front() const { return data_[0]; }
  const T& back() const { return data_[size_ - 1]; }
  const T* begin() const { return data_; }
  const T* end() const { return data_ + size_; }
  operator std::span<const T>() const { return {data_, size_}; }
  std::span<const T> span() const { return {data_, size_}; }

 private:
  std::vector<T> owned_;
  const T* data_ = nullptr;
  std::size_t size_ = 0;
  bool borrowing_ = false;
};

}  // namespace pam
