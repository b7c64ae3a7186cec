// A std::vector whose resize(n) leaves the new elements of a trivial type
// uninitialised. A block's result arrays are written slot by slot by the
// parallel loops that compute them; zeroing them first would have one thread
// touch every new page (on a virtual machine a first touch costs about
// 10 us: a 40,000-observer block's arrays, tens of ms while the other cores
// wait), and the workers then write them anyway. Only for arrays whose
// every element is written before it is read.
#pragma once

#include <memory>
#include <new>
#include <utility>
#include <vector>

namespace heron {

template <class T>
struct UnzeroedAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = UnzeroedAllocator<U>;
  };
  UnzeroedAllocator() = default;
  template <class U>
  UnzeroedAllocator(const UnzeroedAllocator<U>&) noexcept {}
  // Default-initialisation (nothing, for double) instead of value-initialisation.
  template <class U>
  void construct(U* p) noexcept(noexcept(::new(static_cast<void*>(p)) U)) {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};

template <class T>
using UnzeroedVector = std::vector<T, UnzeroedAllocator<T>>;

}  // namespace heron
