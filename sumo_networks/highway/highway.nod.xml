<?xml version="1.0" encoding="UTF-8"?>
<!-- A straight 20 km highway: one edge, three lanes, west to east. -->
<nodes>
    <node id="hw_start" x="0.0" y="0.0" type="priority"/>
    <node id="hw_end" x="20000.0" y="0.0" type="priority"/>
</nodes>
