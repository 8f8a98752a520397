// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: 2026 The Canopy authors
#include "node/tree_context.h"

#include "behaviortree_cpp/tree_node.h"

namespace BT::detail {

TreeContext::TreeContext(std::shared_ptr<TreeClock> clock,
                         std::shared_ptr<WakeUpSignal> wake_up)
    : clock_(std::move(clock)),
      clock_is_steady_(isExactlySteadyClock(*clock_)),
      tick_time_{clock_.get(), 0, false, clock_is_steady_, 0},
      wake_up_(wake_up ? std::move(wake_up) : std::make_shared<WakeUpSignal>()) {}

TreeContext::~TreeContext() { stopTimers(); }

uint64_t TreeContext::addTimer(std::chrono::milliseconds delay, TimerService::Handler handler) {
  std::shared_ptr<TimerService> service;
  {
    std::lock_guard<std::mutex> lock(timers_mutex_);
    if (timers_stopped_) {
      return 0;
    }
    if (!timers_) {
      timers_ = std::make_shared<TimerService>(clock_, /*process_unique_ids=*/true);
      clock_->addListener(timers_);  // a manual clock runs due timers as it moves
    }
    service = timers_;
  }
  return service->add(delay, std::move(handler));
}

void TreeContext::cancelTimer(uint64_t id) {
  if (id == 0) {
    return;
  }
  std::shared_ptr<TimerService> service;
  {
    std::lock_guard<std::mutex> lock(timers_mutex_);
    service = timers_;
  }
  if (service) {
    service->cancel(id, false);
  }
}

void TreeContext::stopTimers() {
  std::shared_ptr<TimerService> timers;
  {
    std::lock_guard<std::mutex> lock(timers_mutex_);
    timers_stopped_ = true;
    timers = std::move(timers_);
  }
  timers.reset();  // joins the thread outside our lock
}

void TreeContext::resumeTimers() {
  std::lock_guard<std::mutex> lock(timers_mutex_);
  timers_stopped_ = false;
}

void armNodeTimer(NodeTimer& timer, const TreeNode& node, std::chrono::milliseconds delay,
                  TimerService::Handler handler) {
  const auto& context = node.treeContext();
  timer.context = context ? context : TreeContext::standalone();
  timer.id = timer.context->addTimer(delay, std::move(handler));
}

void cancelNodeTimer(NodeTimer& timer) {
  if (timer.context) {
    timer.context->cancelTimer(timer.id);
  }
  timer.context.reset();
  timer.id = 0;
}

const std::shared_ptr<TreeContext>& TreeContext::standalone() {
  // Never destroyed: a node in static storage, built before the first call
  // here, would otherwise outlive it and cancel its timer in a freed context
  // at exit. The timer thread, if any, ends with the process.
  static const auto* const instance =
      new std::shared_ptr<TreeContext>(std::make_shared<TreeContext>());
  return *instance;
}

}  // namespace BT::detail
