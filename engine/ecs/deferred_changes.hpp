#pragma once
// Structural changes (destroy, emplace, remove) made while a view is being
// iterated would move elements of the packed arrays under the loop. Instead
// they are queued here and applied, in the order they were made, when the
// outermost loop ends.
#include <cstddef>
#include <functional>
#include <utility>
#include <vector>

namespace fovea::ecs {

class DeferredChanges {
 public:
  bool iterating() const { return depth_ > 0; }
  std::size_t pendingCount() const { return pending_.size(); }

  void defer(std::function<void()> change) { pending_.push_back(std::move(change)); }

  // Held for the duration of one view loop; nested loops stack.
  class Scope {
   public:
    explicit Scope(DeferredChanges& owner) : owner_(owner) { ++owner_.depth_; }
    ~Scope() {
      if (--owner_.depth_ == 0) owner_.applyPending();
    }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    DeferredChanges& owner_;
  };

 private:
  void applyPending() {
    // A change may itself queue nothing (depth is 0 now), so one pass suffices;
    // swap first so the queue is empty even if a change starts another loop.
    std::vector<std::function<void()>> changes;
    changes.swap(pending_);
    for (auto& change : changes) change();
  }

  int depth_ = 0;
  std::vector<std::function<void()>> pending_;
};

}  // namespace fovea::ecs
