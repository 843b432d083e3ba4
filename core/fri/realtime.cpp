#include "fri/realtime.hpp"

#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>

#include <atomic>

namespace capek::fri {
namespace {
// The CPUs the process may use, taken before anything is pinned (static initialisation).
cpu_set_t initial_cpus() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) CPU_ZERO(&set);
  return set;
}
const cpu_set_t g_initial_cpus = initial_cpus();
std::atomic<int> g_loop_cpu{-1};
}  // namespace

bool try_realtime_priority(int priority) {
  if (priority < 1 || priority > 99) return false;
  sched_param p{};
  p.sched_priority = priority;
  return pthread_setschedparam(pthread_self(), SCHED_FIFO, &p) == 0;
}

bool try_pin_to_cpu(int cpu) {
  if (cpu < 0 || cpu >= CPU_SETSIZE) return false;
  cpu_set_t set;
  CPU_ZERO(&set);
  CPU_SET(cpu, &set);
  return pthread_setaffinity_np(pthread_self(), sizeof set, &set) == 0;
}

bool try_lock_memory() {
  return mlockall(MCL_CURRENT | MCL_FUTURE) == 0;
}

Placement place_loop_thread(int cpu, int priority) {
  Placement p;
  p.pinned = cpu >= 0 && try_pin_to_cpu(cpu);
  if (p.pinned) g_loop_cpu = cpu;
  p.realtime = priority > 0 && try_realtime_priority(priority);
  return p;
}

void place_beside_loop() {
  int policy = SCHED_OTHER;
  sched_param param{};
  if (pthread_getschedparam(pthread_self(), &policy, &param) == 0 && policy != SCHED_OTHER) {
    param.sched_priority = 0;
    pthread_setschedparam(pthread_self(), SCHED_OTHER, &param);
  }
  const int loop = g_loop_cpu;
  if (loop < 0 || CPU_COUNT(&g_initial_cpus) == 0) return;
  cpu_set_t set = g_initial_cpus;
  if (CPU_COUNT(&set) > 1) CPU_CLR(loop, &set);
  pthread_setaffinity_np(pthread_self(), sizeof set, &set);
}

int last_cpu() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) != 0) return 0;
  int last = 0;
  for (int i = 0; i < CPU_SETSIZE; ++i)
    if (CPU_ISSET(i, &set)) last = i;
  return last;
}

}  // namespace capek::fri
