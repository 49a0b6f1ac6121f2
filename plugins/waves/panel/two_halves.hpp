// The panel loops' parallelism: a range split at `half`, the upper part on a
// thread of its own. Each index is computed the same way on either thread,
// so the results do not depend on the split (the same bits on any machine).
#pragma once

#include <exception>
#include <thread>

namespace undertow::waves {

template <class Index, class Body> void in_two_halves(Index half, Index n, const Body &body) {
    std::thread other([&] { body(half, n); });
    try {
        body(Index{0}, half);
    } catch (...) {
        other.join();
        throw;
    }
    other.join();
}

} // namespace undertow::waves
