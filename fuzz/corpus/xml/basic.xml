<root BTCPP_format="4" main_tree_to_execute="Main">
  <BehaviorTree ID="Main">
    <Sequence>
      <Script code="x := 1"/>
      <Leaf in="{x}" out="{y}" _skipIf="x > 5"/>
      <SubTree ID="Sub" a="{y}" _autoremap="true"/>
      <Fallback><Inverter><AlwaysSuccess/></Inverter><Leaf text="hello"/></Fallback>
      <Parallel success_count="1"><Leaf/><AlwaysFailure/></Parallel>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Sub">
    <ReactiveSequence><Leaf in="{a}"/><Repeat num_cycles="2"><Leaf/></Repeat></ReactiveSequence>
  </BehaviorTree>
</root>
