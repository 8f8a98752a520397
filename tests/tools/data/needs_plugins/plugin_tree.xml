<?xml version="1.0"?>
<!-- Uses the nodes of tests/plugins/test_plugin.cpp. -->
<root BTCPP_format="4">
  <BehaviorTree ID="Drive">
    <Sequence>
      <PluginCheck/>
      <PluginDrive speed="36kmh" mps="{mps}"/>
    </Sequence>
  </BehaviorTree>
</root>
