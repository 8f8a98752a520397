<?xml version="1.0" encoding="UTF-8"?>
<!-- A tree in both node forms, with subtrees, scripts, ports and conditions.
     Loaded by the XML tests; validated against writeTreeXSD by xsd_test. -->
<root BTCPP_format="4" main_tree_to_execute="Mission">
  <BehaviorTree ID="Mission">
    <Sequence name="mission">
      <Script code="attempts := 0; target := 'shelf'"/>
      <SubTree ID="Approach" name="approach" goal="{target}" _autoremap="false"/>
      <Fallback>
        <TestCondition name="object_seen" _skipIf="attempts &gt; 3"/>
        <RetryUntilSuccessful num_attempts="3">
          <SyncAction name="look_around" _onSuccess="attempts += 1"/>
        </RetryUntilSuccessful>
      </Fallback>
      <Action ID="AsyncAction" name="grab"/>
      <Timeout msec="5000">
        <Decorator ID="Inverter">
          <Condition ID="TestCondition" name="dropped"/>
        </Decorator>
      </Timeout>
    </Sequence>
  </BehaviorTree>
  <BehaviorTree ID="Approach">
    <ReactiveSequence>
      <TestCondition name="path_clear"/>
      <AsyncAction name="drive" _while="goal != ''"/>
    </ReactiveSequence>
  </BehaviorTree>
</root>
