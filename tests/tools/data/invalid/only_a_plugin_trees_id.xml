<root BTCPP_format="4">
  <BehaviorTree ID="PluginTree">
    <AlwaysFailure/>
  </BehaviorTree>
</root>
