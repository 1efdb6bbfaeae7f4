// Real-time scheduling for the motion loop's processes (as LoLA clients run on the NAO): SCHED_FIFO at a
// priority, set before any thread is created so Fast DDS's threads inherit it.
#pragma once

#include <sched.h>

#include <cerrno>
#include <cstring>
#include <string>

namespace naoloop::util {

// priority 0: normal scheduling (nothing changes). 1..99: SCHED_FIFO. Returns "" on success, else why
// not (e.g. not permitted without CAP_SYS_NICE); the caller goes on with normal scheduling.
inline std::string set_realtime_priority(int priority) {
  if (priority <= 0) return "";
  sched_param param{};
  param.sched_priority = priority;
  if (sched_setscheduler(0, SCHED_FIFO, &param) != 0) {
    return std::string("cannot use SCHED_FIFO priority ") + std::to_string(priority) + ": " +
           std::strerror(errno);
  }
  return "";
}

}  // namespace naoloop::util
