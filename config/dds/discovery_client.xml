<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Discovery Server client profile: participants discover each other through a Fast DDS Discovery
  Server instead of multicast (for networks that do not pass multicast, such as most WiFi).
  Start the server on the station with
      fastdds discovery -i 0 -l <station ip> -p 11811
  (server id 0 has the GUID prefix 44.53.00.5f.45.50.52.4f.53.49.4d.41) and give every process
  the server's address: NAOLOOP_DISCOVERY_SERVER=<station ip>:11811 in the environment or the
  option discovery-server on the command line (ROS_DISCOVERY_SERVER is honoured too; same syntax:
  several servers separated by ';', the position is the server id). Without one, the server
  below on 127.0.0.1:11811 is used (server and clients on one host).
  Transports as in lan.xml: UDPv4 on every interface, shared memory only between processes of
  the same host (Fast DDS matches SHM locators to the host id), so robot to station is UDP.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>naoloop_shm_ds</transport_id>
        <type>SHM</type>
        <segment_size>33554432</segment_size>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>naoloop_udp_ds</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="naoloop_participant" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>naoloop_shm_ds</transport_id>
          <transport_id>naoloop_udp_ds</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>CLIENT</discoveryProtocol>
            <discoveryServersList>
              <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
                <metatrafficUnicastLocatorList>
                  <locator><udpv4><address>127.0.0.1</address><port>11811</port></udpv4></locator>
                </metatrafficUnicastLocatorList>
              </RemoteServer>
            </discoveryServersList>
            <leaseDuration><sec>6</sec></leaseDuration>
            <leaseAnnouncement><sec>2</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
