<?xml version="1.0" encoding="UTF-8" ?>
<!--
  LAN transport profile for real robots and a station on the team's network. Chosen on purpose
  (the profile named lan, or NAOLOOP_DDS_PROFILE=lan) on every robot and on the station:
  - UDPv4 on every interface (no whitelist): each participant announces the addresses of its
    host's interfaces (not 127.0.0.1 while the host has another address) and is reached there.
  - Shared memory only between processes of the same host (on the robot: camera images from
    naoloop-sensing to naoloop-marker-detection). Fast DDS offers a peer's SHM locators only to
    participants whose host id (derived from the host's network addresses) is the same, so traffic
    between the robot and the station always goes over UDP.
  - Standard multicast discovery (SIMPLE: 239.255.0.1, port 7400 + 250 * domain), which needs a
    network that passes multicast. Where it does not (many WiFi access points), keep this
    profile and discover through a Fast DDS Discovery Server instead: start
    `fastdds discovery -i 0 -l <station ip> -p 11811` on the station and set
    NAOLOOP_DISCOVERY_SERVER=<station ip>:11811 for every process (or pass the option of that
    name, discovery-server; ROS_DISCOVERY_SERVER works too).
  Start the robot's services after its network interface is up: the host id is taken when the
  first participant of a process is created.
  Tests use it only inside network namespaces that they create themselves.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>naoloop_shm_lan</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>naoloop_udp_lan</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="naoloop_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>naoloop_shm_lan</transport_id>
          <transport_id>naoloop_udp_lan</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
