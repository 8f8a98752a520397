<root BTCPP_format="4" main_tree_to_execute="Nope">
  <BehaviorTree ID="Main">
    <AlwaysSuccess/>
  </BehaviorTree>
</root>
