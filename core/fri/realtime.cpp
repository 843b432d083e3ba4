#include "fri/realtime.hpp"

#include <pthread.h>
#include <sched.h>

namespace capek::fri {

bool try_realtime_priority(int priority) {
  if (priority < 1 || priority > 99) return false;
  sched_param p{};
  p.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
}

}  // namespace capek::fri
