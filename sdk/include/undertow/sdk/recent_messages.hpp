// The store behind the "what went wrong just now" functions (env_last_error
// in every plugin, undertow_last_error in the loader): one per thread, one
// message per id, the kSlots ids used most recently kept (setting or reading
// a message is a use). A list keeps each string where it is while others
// come and go, so a pointer given out stays valid until the next use of its
// id, or until kSlots other ids have been used since.
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <string>

namespace undertow {

class RecentMessages {
  public:
    static constexpr size_t kSlots = 64;

    // The message of id, made empty if id had none; may forget the least
    // recently used id.
    std::string &slot(uint64_t id) {
        if (auto it = touch(id); it != recent_.end()) return it->message;
        recent_.push_front(Slot{id, {}});
        if (recent_.size() > kSlots) recent_.pop_back();
        return recent_.front().message;
    }

    // The message of id, or "" when there is none.
    const char *find(uint64_t id) {
        const auto it = touch(id);
        return it == recent_.end() ? "" : it->message.c_str();
    }

  private:
    struct Slot {
        uint64_t id;
        std::string message;
    };
    std::list<Slot>::iterator touch(uint64_t id) {
        for (auto it = recent_.begin(); it != recent_.end(); ++it)
            if (it->id == id) {
                recent_.splice(recent_.begin(), recent_, it);
                return recent_.begin();
            }
        return recent_.end();
    }
    std::list<Slot> recent_; // most recently used first
};

} // namespace undertow
