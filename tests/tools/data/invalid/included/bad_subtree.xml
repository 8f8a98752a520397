<?xml version="1.0"?>
<root BTCPP_format="4">
  <BehaviorTree ID="Bad">
    <FlyToTheMoon/>
  </BehaviorTree>
</root>
