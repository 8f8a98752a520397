<?xml version="1.0"?>
<!-- Repeat without num_cycles (line 5): a creation warning, an error with strict validation. -->
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Repeat>
      <AlwaysSuccess/>
    </Repeat>
  </BehaviorTree>
</root>
