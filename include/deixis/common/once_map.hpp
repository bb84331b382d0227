#pragma once
// A map whose values are computed once, by whichever thread asks first, and
// then shared: the planner's edge, plan and validation caches. A thread asking
// for a key another thread is computing waits for it instead of computing it
// again. Values depend only on their key, so who computes them never changes
// a result.
#include <condition_variable>
#include <cstddef>
#include <mutex>
#include <unordered_map>
#include <utility>

namespace deixis {

template <class Key, class Value, class Hash = std::hash<Key>>
class OnceMap {
 public:
  // The value for `key`: found, or computed by compute() outside the lock.
  // Returns true when this call did not compute it. If compute() throws, the
  // key is forgotten (a later call computes it again) and the exception propagates.
  template <class F>
  bool get_or_compute(const Key& key, Value& out, F&& compute) {
    std::unique_lock<std::mutex> lock(mu_);
    for (;;) {
      auto it = map_.find(key);
      if (it == map_.end()) break;
      if (it->second.ready) {
        out = it->second.value;
        return true;
      }
      done_.wait(lock);  // in flight on another thread (or erased after it threw)
    }
    map_.emplace(key, Slot{});
    lock.unlock();
    Value v;
    try {
      v = compute();
    } catch (...) {
      lock.lock();
      map_.erase(key);
      done_.notify_all();
      throw;
    }
    lock.lock();
    auto& slot = map_[key];
    slot.value = v;
    slot.ready = true;
    done_.notify_all();
    out = std::move(v);
    return false;
  }

  std::size_t size() const {
    std::lock_guard<std::mutex> lock(mu_);
    return map_.size();
  }

 private:
  struct Slot {
    Value value{};
    bool ready = false;  // false: a thread is computing it
  };
  mutable std::mutex mu_;
  std::condition_variable done_;
  std::unordered_map<Key, Slot, Hash> map_;
};

}  // namespace deixis
