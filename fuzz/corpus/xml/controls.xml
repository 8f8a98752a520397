<root BTCPP_format="4">
  <BehaviorTree ID="Main">
    <IfThenElse>
      <ScriptCondition code="true"/>
      <Switch2 variable="1" case_1="1" case_2="2"><Leaf/><Leaf/><Leaf/></Switch2>
      <TryCatch><Leaf/><AlwaysFailure/><Leaf/></TryCatch>
    </IfThenElse>
  </BehaviorTree>
  <TreeNodesModel><SubTree ID="X"><input_port name="p" default="1"/></SubTree></TreeNodesModel>
</root>
