#pragma once
// FRI's deadlines are a period (1–10 ms): on a loaded machine a thread of normal priority can
// be kept off the CPU for longer than that. SCHED_FIFO where the system allows it (root or
// CAP_SYS_NICE); every thread that uses it blocks on I/O between its short bursts of work.
namespace capek::fri {

// The calling thread to SCHED_FIFO at `priority` (1–99). False, and nothing changes, when
// the system refuses; callers go on at normal priority.
bool try_realtime_priority(int priority);

// The calling thread onto one CPU. False, and nothing changes, when that CPU is not available.
bool try_pin_to_cpu(int cpu);
// Every page of the process locked in memory, now and later (mlockall), so no page fault can
// stall a cycle. False when the system refuses.
bool try_lock_memory();

// The highest-numbered CPU this process may use (0 on a single CPU).
int last_cpu();

// The thread that does FRI's exchange (the loop's), placed as `capek bench fri --pin same`
// measures it: on `cpu` (the last one; < 0 leaves it on every CPU) and at SCHED_FIFO `priority`,
// each where allowed. The link's keeper goes on the same CPU (FriLinkSettings::cpu). What was
// granted comes back; the CPU is remembered for place_beside_loop().
struct Placement {
  bool pinned = false;
  bool realtime = false;
};
Placement place_loop_thread(int cpu, int priority);

// A helper thread started from the loop's thread (the recorder, the cleaning's planning): threads
// inherit their creator's CPU and scheduling, which would put such work on the loop's CPU at its
// priority. This one goes back to normal priority and, when the loop is pinned, to every CPU the
// process started with but the loop's (all of them if that leaves none).
void place_beside_loop();

}  // namespace capek::fri
