#pragma once
namespace flatarm::test {
/// Number of global operator new calls so far (link alloc_counter.cpp).
long allocations() noexcept;
}  // namespace flatarm::test
