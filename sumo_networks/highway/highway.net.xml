<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:31:55 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="highway/highway.nod.xml"/>
        <edge-files value="highway/highway.edg.xml"/>
    </input>

    <output>
        <output-file value="highway/highway.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,20000.00,0.00" origBoundary="0.00,0.00,20000.00,0.00" projParameter="!"/>

    <edge id="hw" from="hw_start" to="hw_end" priority="-1">
        <lane id="hw_0" index="0" speed="40.00" length="20000.00" shape="0.00,-8.00 20000.00,-8.00"/>
        <lane id="hw_1" index="1" speed="40.00" length="20000.00" shape="0.00,-4.80 20000.00,-4.80"/>
        <lane id="hw_2" index="2" speed="40.00" length="20000.00" shape="0.00,-1.60 20000.00,-1.60"/>
    </edge>

    <junction id="hw_end" type="dead_end" x="20000.00" y="0.00" incLanes="hw_0 hw_1 hw_2" intLanes="" shape="20000.00,-9.60 20000.00,0.00"/>
    <junction id="hw_start" type="dead_end" x="0.00" y="0.00" incLanes="" intLanes="" shape="0.00,0.00 0.00,-9.60"/>

</net>
