<?xml version="1.0" encoding="UTF-8"?>
<!-- A ring road of radius 400 m (about 2513 m around), counter-clockwise, in 4 quarter-circle edges. -->
<nodes>
    <node id="ring_n0" x="400.000" y="0.000" type="priority"/>
    <node id="ring_n1" x="0.000" y="400.000" type="priority"/>
    <node id="ring_n2" x="-400.000" y="0.000" type="priority"/>
    <node id="ring_n3" x="-0.000" y="-400.000" type="priority"/>
</nodes>
