<?xml version="1.0" encoding="UTF-8"?>
<!-- the ROS-facing side of picket-ros2-bridge (its participant in ROS_DOMAIN_ID): loopback only, like the
     fleet's config, but with no discovery tag (ROS peers carry none, so a tagged participant never meets
     them) and a fixed participant index, so a ROS node whose DDS only sends unicast discovery to
     127.0.0.1 (Fast DDS's loopback profile, idl/ros2/fastdds-loopback.xml) finds it on the well-known
     ports; 8 MB receive buffers for 640x480 images. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${PICKET_DDS_INTERFACE:-lo}" multicast="true"/>
      </Interfaces>
      <AllowMulticast>true</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>32</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
      <LeaseDuration>1s</LeaseDuration>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="8MB"/>
    </Internal>
    <Tracing>
      <Verbosity>${PICKET_DDS_VERBOSITY:-warning}</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
