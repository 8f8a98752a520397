<?xml version="1.0"?>
<!-- Built-in nodes only: `canopy validate` creates it without plugins, and
     tests/tools/make_btlog.cpp logs it on a ManualClock for `canopy replay`. -->
<root BTCPP_format="4" main_tree_to_execute="Mission">
  <BehaviorTree ID="Mission">
    <Sequence name="mission">
      <AlwaysSuccess name="take_off"/>
      <Sleep name="fly" msec="1500"/>
      <SubTree ID="Land" name="land"/>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Land">
    <Inverter name="refuse">
      <AlwaysSuccess name="touch_down"/>
    </Inverter>
  </BehaviorTree>
</root>
