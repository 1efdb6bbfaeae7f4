<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The secure profile: DDS Security's builtin plugins, layered on whichever transport profile a
  process uses (loopback, lan, discovery-client or a file). It is applied when a process is given a
  team security directory (the option security, or NAOLOOP_SECURITY_DIR); without one nothing
  changes. The participant's files (identity CA, certificate, private key, permissions CA,
  governance, permissions) are added from that directory as file:// properties, after a check of
  each (see common/platform/security/security_files.h). `naoloop security init DIR` makes the directory.
    PKI-DH              authentication: X.509 certificates of the team's identity CA, ECDH key
                        agreement during the handshake
    Access-Permissions  the governance (how each topic is protected) and the participant's
                        permissions, both S/MIME-signed by the team's permissions CA
    AES-GCM-GMAC        encryption (AES-GCM) and message authentication (GMAC) as the governance asks
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <participant profile_name="naoloop_secure">
      <rtps>
        <propertiesPolicy>
          <properties>
            <property><name>dds.sec.auth.plugin</name><value>builtin.PKI-DH</value></property>
            <property><name>dds.sec.access.plugin</name><value>builtin.Access-Permissions</value></property>
            <property><name>dds.sec.crypto.plugin</name><value>builtin.AES-GCM-GMAC</value></property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>
  </profiles>
</dds>
