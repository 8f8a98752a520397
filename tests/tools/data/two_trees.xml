<?xml version="1.0"?>
<!-- No main_tree_to_execute and two trees: `canopy validate` creates both. -->
<root BTCPP_format="4">
  <BehaviorTree ID="First">
    <Sequence>
      <AlwaysSuccess/>
      <AlwaysSuccess/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Second">
    <Inverter>
      <AlwaysFailure/>
    </Inverter>
  </BehaviorTree>
</root>
