#include "platform/dds/participant_id.h"

#include <filesystem>
#include <system_error>

namespace naoloop::dds {

namespace {
// Fast DDS's default port parameters (PortParameters): base 7400, domain gain 250, participant
// gain 2, user-unicast offset 11.
constexpr std::uint32_t kPortBase = 7400;
constexpr std::uint32_t kDomainGain = 250;
constexpr std::uint32_t kParticipantGain = 2;
constexpr std::uint32_t kUserUnicastOffset = 11;
}  // namespace

std::string shared_memory_port_path(std::uint32_t domain_id, std::uint32_t participant_id,
                                    const std::string& shm_dir) {
  const std::uint32_t port =
      kPortBase + kDomainGain * domain_id + kUserUnicastOffset + kParticipantGain * participant_id;
  return shm_dir + "/fastrtps_port" + std::to_string(port);
}

std::vector<std::uint32_t> unused_shared_memory_participant_ids(std::uint32_t domain_id,
                                                                std::uint32_t id_count,
                                                                const std::string& shm_dir) {
  std::vector<std::uint32_t> ids;
  for (std::uint32_t id = 0; id < id_count; ++id) {
    std::error_code error;
    if (!std::filesystem::exists(shared_memory_port_path(domain_id, id, shm_dir), error) && !error) {
      ids.push_back(id);
    }
  }
  return ids;
}

}  // namespace naoloop::dds
