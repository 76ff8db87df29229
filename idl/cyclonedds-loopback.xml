<?xml version="1.0" encoding="UTF-8"?>
<!-- picket's Cyclone DDS configuration: every process the project starts uses it (CYCLONEDDS_URI).
     DDS stays on loopback; multicast is forced on lo (it has no MULTICAST flag) so discovery does not
     fall back to participant indices and their 9-participant limit. PICKET_DDS_MULTICAST=spdp keeps
     multicast for discovery only: `picket up` gives that to the processes that only read what many
     write (the monitor, the recorders, the ROS 2 bridge), so truth and telemetry reach them unicast
     instead of every robot. A 1 s participant lease notices dead processes fast; PICKET_DDS_TAG keeps
     parallel fleets and test runs apart; PICKET_DDS_INTERFACE names the interface inside the fault
     tests' own network namespaces (never a real one). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${PICKET_DDS_INTERFACE:-lo}" multicast="true"/>
      </Interfaces>
      <AllowMulticast>${PICKET_DDS_MULTICAST:-true}</AllowMulticast>
      <MaxMessageSize>65500B</MaxMessageSize>
    </General>
    <Discovery>
      <ParticipantIndex>none</ParticipantIndex>
      <LeaseDuration>${PICKET_DDS_LEASE:-1s}</LeaseDuration>
      <Tag>${PICKET_DDS_TAG:-picket}</Tag>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="8MB"/>
      <Watermarks>
        <WhcHighInit>${PICKET_DDS_WHC_HIGH_INIT:-30kB}</WhcHighInit>
        <WhcAdaptive>${PICKET_DDS_WHC_ADAPTIVE:-true}</WhcAdaptive>
      </Watermarks>
      <Test>
        <XmitLossiness>${PICKET_DDS_XMIT_LOSS_PERMILLE:-0}</XmitLossiness>
      </Test>
    </Internal>
    <Tracing>
      <Verbosity>${PICKET_DDS_VERBOSITY:-warning}</Verbosity>
      <OutputFile>stderr</OutputFile>
    </Tracing>
  </Domain>
</CycloneDDS>
