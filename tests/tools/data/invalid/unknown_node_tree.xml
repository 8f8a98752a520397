<?xml version="1.0"?>
<!-- Line 7 uses a node type nobody registered: the error must name this file and line 7. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <AlwaysSuccess/>
      <FlyToTheMoon/>
    </Sequence>
  </BehaviorTree>
</root>
