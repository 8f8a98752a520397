<?xml version="1.0"?>
<!-- Not well formed: </Fallback> on line 7 closes <Sequence>. -->
<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
    </Fallback>
  </BehaviorTree>
</root>
