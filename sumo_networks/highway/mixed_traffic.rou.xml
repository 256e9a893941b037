<?xml version="1.0" encoding="UTF-8"?>
<!-- Background traffic of scenarios/mixed_traffic.yaml on the three-lane
     highway: two flows that keep to lanes 1 and 2, a slow truck ahead in the
     platoon's lane 0, and a car that appears between the leader and the
     first follower 5 s into the run (insertionChecks none: a cut-in), drives
     2 m/s slower than the platoon and leaves the road at 1500 m. -->
<routes>
  <vType id="car" length="4.5" maxSpeed="30" sigma="0" lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1"/>
  <vType id="truck" length="12" maxSpeed="20" accel="1" decel="3" sigma="0" lcKeepRight="0" lcSpeedGain="0"
         lcStrategic="-1" vClass="truck" guiShape="truck" color="0.6,0.6,0.6"/>
  <vType id="pushy" length="3.5" minGap="0.5" tau="0.05" accel="2" decel="6" maxSpeed="23" sigma="0"
         lcKeepRight="0" lcSpeedGain="0" lcStrategic="-1" color="1,0,1"/>
  <vehicle id="truck" type="truck" depart="0" departPos="500" departLane="0" departSpeed="20">
    <route edges="hw"/>
  </vehicle>
  <vehicle id="cut_in" type="pushy" depart="5" departPos="316" departLane="0" departSpeed="23" arrivalPos="1500"
           insertionChecks="none">
    <route edges="hw"/>
  </vehicle>
  <flow id="middle" type="car" begin="0" end="120" period="4" departLane="1" departPos="0" departSpeed="max" from="hw" to="hw"/>
  <flow id="fast" type="car" begin="0" end="120" period="6" departLane="2" departPos="0" departSpeed="max" from="hw" to="hw"/>
</routes>
