<?xml version="1.0"?>
<!-- The error is in the included file: the message names it, not this one. -->
<root BTCPP_format="4" main_tree_to_execute="Main">
  <include path="included/../included/bad_subtree.xml"/>
  <BehaviorTree ID="Main">
    <SubTree ID="Bad"/>
  </BehaviorTree>
</root>
