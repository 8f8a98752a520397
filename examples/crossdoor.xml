<?xml version="1.0"?>
<!-- Tutorial 5: the door-crossing robot, with a subtree. -->
<root BTCPP_format="4" main_tree_to_execute="MainTree">
  <BehaviorTree ID="DoorClosed">
    <Fallback name="tryOpen">
      <OpenDoor/>
      <RetryUntilSuccessful num_attempts="5">
        <PickLock/>
      </RetryUntilSuccessful>
      <SmashDoor/>
    </Fallback>
  </BehaviorTree>

  <BehaviorTree ID="MainTree">
    <Sequence>
      <Fallback>
        <Inverter>
          <IsDoorClosed/>
        </Inverter>
        <SubTree ID="DoorClosed"/>
      </Fallback>
      <PassThroughDoor/>
    </Sequence>
  </BehaviorTree>
</root>
