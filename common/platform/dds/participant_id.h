// The participant id a new participant takes on this host, chosen so that it never reuses a
// shared-memory port that another process may still hold.
//
// Fast DDS 2.9's shared-memory transport names a participant's input port after its user-unicast
// port number (/dev/shm/fastrtps_port<7411 + 250 domain + 2 id>). A process killed with SIGKILL
// leaves its port behind. When Fast DDS gives a restarted process the same participant id, the
// new process finds that port unhealthy, removes it and creates a new one under the same name; the
// live participants that sent to the dead process keep the removed port mapped and go on writing
// into it, so nothing they send reaches the restarted process (its readings still reach them:
// their ports are intact). A station restarted with --resume hears no detection, a restarted robot
// never receives the station's command. Fast DDS fixed this after 2.9 (eProsima/Fast-DDS#4728);
// here a process's first participant on a domain takes the lowest id whose port does not exist (a
// restarted service has one) and that the process does not hold already (Fast DDS's ids are
// process-wide, across domains: it refuses an id in use). A clean exit removes the port, so only
// the ports of killed processes are skipped.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace naoloop::dds {

// The port file of participant `participant_id` on `domain_id` (Fast DDS's default port numbers).
std::string shared_memory_port_path(std::uint32_t domain_id, std::uint32_t participant_id,
                                    const std::string& shm_dir = "/dev/shm");

// The ids in [0, id_count) whose port file does not exist in `shm_dir`, lowest first: the caller
// tries them in turn; empty when every one exists (the caller leaves the choice to Fast DDS).
std::vector<std::uint32_t> unused_shared_memory_participant_ids(std::uint32_t domain_id,
                                                                std::uint32_t id_count,
                                                                const std::string& shm_dir = "/dev/shm");

}  // namespace naoloop::dds
