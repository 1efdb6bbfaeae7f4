<?xml version="1.0" encoding="UTF-8" ?>
<!--
  LAN transport profile for real robots and a station on the team's network. Chosen on purpose
  (naoloop --dds-profile lan, or NAOLOOP_DDS_PROFILE=lan): it uses Fast DDS's builtin transports
  (shared memory on one host, UDPv4 on every interface) and standard multicast discovery
  (SIMPLE, port 7400 + 250 * domain).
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
