<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12 07:31:55 by Eclipse SUMO netconvert Version 1.15.0
<configuration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="ring/ring.nod.xml"/>
        <edge-files value="ring/ring.edg.xml"/>
    </input>

    <output>
        <output-file value="ring/ring.net.xml"/>
    </output>

    <junctions>
        <no-turnarounds value="true"/>
    </junctions>

</configuration>
-->

<net version="1.9" junctionCornerDetail="5" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="400.00,400.00" convBoundary="0.00,0.00,800.00,800.00" origBoundary="-400.00,-400.00,400.00,400.00" projParameter="!"/>

    <edge id=":ring_n0_0" function="internal">
        <lane id=":ring_n0_0_0" index="0" speed="30.00" length="0.31" shape="804.79,399.76 804.80,399.90 804.80,400.00 804.80,400.10 804.79,400.24"/>
        <lane id=":ring_n0_0_1" index="1" speed="30.00" length="0.31" shape="801.60,399.92 801.60,399.97 801.60,400.00 801.60,400.03 801.60,400.08"/>
    </edge>
    <edge id=":ring_n1_0" function="internal">
        <lane id=":ring_n1_0_0" index="0" speed="30.00" length="0.31" shape="400.24,804.79 400.10,804.80 400.00,804.80 399.90,804.80 399.76,804.79"/>
        <lane id=":ring_n1_0_1" index="1" speed="30.00" length="0.31" shape="400.08,801.60 400.03,801.60 400.00,801.60 399.97,801.60 399.92,801.60"/>
    </edge>
    <edge id=":ring_n2_0" function="internal">
        <lane id=":ring_n2_0_0" index="0" speed="30.00" length="0.31" shape="-4.79,400.24 -4.80,400.10 -4.80,400.00 -4.80,399.90 -4.79,399.76"/>
        <lane id=":ring_n2_0_1" index="1" speed="30.00" length="0.31" shape="-1.60,400.08 -1.60,400.03 -1.60,400.00 -1.60,399.97 -1.60,399.92"/>
    </edge>
    <edge id=":ring_n3_0" function="internal">
        <lane id=":ring_n3_0_0" index="0" speed="30.00" length="0.31" shape="399.76,-4.79 399.90,-4.80 400.00,-4.80 400.10,-4.80 400.24,-4.79"/>
        <lane id=":ring_n3_0_1" index="1" speed="30.00" length="0.31" shape="399.92,-1.60 399.97,-1.60 400.00,-1.60 400.03,-1.60 400.08,-1.60"/>
    </edge>

    <edge id="ring_0" from="ring_n0" to="ring_n1" priority="-1" shape="800.00,400.00 798.07,439.21 792.31,478.04 782.78,516.11 769.55,553.07 752.77,588.56 732.59,622.23 709.20,653.76 682.84,682.84 653.76,709.20 622.23,732.59 588.56,752.77 553.07,769.55 516.11,782.78 478.04,792.31 439.21,798.07 400.00,800.00">
        <lane id="ring_0_0" index="0" speed="30.00" length="632.78" shape="804.79,400.24 802.86,439.68 797.03,478.97 787.37,517.51 773.99,554.91 757.01,590.82 736.58,624.90 712.92,656.81 686.24,686.24 656.81,712.92 624.90,736.58 590.82,757.01 554.91,773.99 517.51,787.37 478.97,797.03 439.68,802.86 400.24,804.79"/>
        <lane id="ring_0_1" index="1" speed="30.00" length="632.78" shape="801.60,400.08 799.67,439.36 793.89,478.35 784.31,516.58 771.03,553.69 754.18,589.31 733.92,623.12 710.44,654.77 683.98,683.98 654.77,710.44 623.12,733.92 589.31,754.18 553.69,771.03 516.58,784.31 478.35,793.89 439.36,799.67 400.08,801.60"/>
    </edge>
    <edge id="ring_1" from="ring_n1" to="ring_n2" priority="-1" shape="400.00,800.00 360.79,798.07 321.96,792.31 283.89,782.78 246.93,769.55 211.44,752.77 177.77,732.59 146.24,709.20 117.16,682.84 90.80,653.76 67.41,622.23 47.23,588.56 30.45,553.07 17.22,516.11 7.69,478.04 1.93,439.21 0.00,400.00">
        <lane id="ring_1_0" index="0" speed="30.00" length="632.78" shape="399.76,804.79 360.32,802.86 321.03,797.03 282.49,787.37 245.09,773.99 209.18,757.01 175.10,736.58 143.19,712.92 113.76,686.24 87.08,656.81 63.42,624.90 42.99,590.82 26.01,554.91 12.63,517.51 2.97,478.97 -2.86,439.68 -4.79,400.24"/>
        <lane id="ring_1_1" index="1" speed="30.00" length="632.78" shape="399.92,801.60 360.64,799.67 321.65,793.89 283.42,784.31 246.31,771.03 210.69,754.18 176.88,733.92 145.23,710.44 116.02,683.98 89.56,654.77 66.08,623.12 45.82,589.31 28.97,553.69 15.69,516.58 6.11,478.35 0.33,439.36 -1.60,400.08"/>
    </edge>
    <edge id="ring_2" from="ring_n2" to="ring_n3" priority="-1" shape="0.00,400.00 1.93,360.79 7.69,321.96 17.22,283.89 30.45,246.93 47.23,211.44 67.41,177.77 90.80,146.24 117.16,117.16 146.24,90.80 177.77,67.41 211.44,47.23 246.93,30.45 283.89,17.22 321.96,7.69 360.79,1.93 400.00,0.00">
        <lane id="ring_2_0" index="0" speed="30.00" length="632.78" shape="-4.79,399.76 -2.86,360.32 2.97,321.03 12.63,282.49 26.01,245.09 42.99,209.18 63.42,175.10 87.08,143.19 113.76,113.76 143.19,87.08 175.10,63.42 209.18,42.99 245.09,26.01 282.49,12.63 321.03,2.97 360.32,-2.86 399.76,-4.79"/>
        <lane id="ring_2_1" index="1" speed="30.00" length="632.78" shape="-1.60,399.92 0.33,360.64 6.11,321.65 15.69,283.42 28.97,246.31 45.82,210.69 66.08,176.88 89.56,145.23 116.02,116.02 145.23,89.56 176.88,66.08 210.69,45.82 246.31,28.97 283.42,15.69 321.65,6.11 360.64,0.33 399.92,-1.60"/>
    </edge>
    <edge id="ring_3" from="ring_n3" to="ring_n0" priority="-1" shape="400.00,0.00 439.21,1.93 478.04,7.69 516.11,17.22 553.07,30.45 588.56,47.23 622.23,67.41 653.76,90.80 682.84,117.16 709.20,146.24 732.59,177.77 752.77,211.44 769.55,246.93 782.78,283.89 792.31,321.96 798.07,360.79 800.00,400.00">
        <lane id="ring_3_0" index="0" speed="30.00" length="632.78" shape="400.24,-4.79 439.68,-2.86 478.97,2.97 517.51,12.63 554.91,26.01 590.82,42.99 624.90,63.42 656.81,87.08 686.24,113.76 712.92,143.19 736.58,175.10 757.01,209.18 773.99,245.09 787.37,282.49 797.03,321.03 802.86,360.32 804.79,399.76"/>
        <lane id="ring_3_1" index="1" speed="30.00" length="632.78" shape="400.08,-1.60 439.36,0.33 478.35,6.11 516.58,15.69 553.69,28.97 589.31,45.82 623.12,66.08 654.77,89.56 683.98,116.02 710.44,145.23 733.92,176.88 754.18,210.69 771.03,246.31 784.31,283.42 793.89,321.65 799.67,360.64 801.60,399.92"/>
    </edge>

    <junction id="ring_n0" type="priority" x="800.00" y="400.00" incLanes="ring_3_0 ring_3_1" intLanes=":ring_n0_0_0 :ring_n0_0_1" shape="806.39,399.69 800.00,400.00 806.39,400.31 806.40,400.08 806.40,400.00 806.40,399.92">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring_n1" type="priority" x="400.00" y="800.00" incLanes="ring_0_0 ring_0_1" intLanes=":ring_n1_0_0 :ring_n1_0_1" shape="400.31,806.39 400.00,800.00 399.69,806.39 399.92,806.40 400.00,806.40 400.08,806.40">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring_n2" type="priority" x="0.00" y="400.00" incLanes="ring_1_0 ring_1_1" intLanes=":ring_n2_0_0 :ring_n2_0_1" shape="-6.39,400.31 0.00,400.00 -6.39,399.69 -6.40,399.92 -6.40,400.00 -6.40,400.08">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="ring_n3" type="priority" x="400.00" y="0.00" incLanes="ring_2_0 ring_2_1" intLanes=":ring_n3_0_0 :ring_n3_0_1" shape="400.00,0.00 400.31,-6.39 400.08,-6.40 400.00,-6.40 399.92,-6.40 399.69,-6.39">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>

    <connection from="ring_0" to="ring_1" fromLane="0" toLane="0" via=":ring_n1_0_0" dir="s" state="M"/>
    <connection from="ring_0" to="ring_1" fromLane="1" toLane="1" via=":ring_n1_0_1" dir="s" state="M"/>
    <connection from="ring_1" to="ring_2" fromLane="0" toLane="0" via=":ring_n2_0_0" dir="s" state="M"/>
    <connection from="ring_1" to="ring_2" fromLane="1" toLane="1" via=":ring_n2_0_1" dir="s" state="M"/>
    <connection from="ring_2" to="ring_3" fromLane="0" toLane="0" via=":ring_n3_0_0" dir="s" state="M"/>
    <connection from="ring_2" to="ring_3" fromLane="1" toLane="1" via=":ring_n3_0_1" dir="s" state="M"/>
    <connection from="ring_3" to="ring_0" fromLane="0" toLane="0" via=":ring_n0_0_0" dir="s" state="M"/>
    <connection from="ring_3" to="ring_0" fromLane="1" toLane="1" via=":ring_n0_0_1" dir="s" state="M"/>

    <connection from=":ring_n0_0" to="ring_0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n0_0" to="ring_0" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_n1_0" to="ring_1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n1_0" to="ring_1" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_n2_0" to="ring_2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n2_0" to="ring_2" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":ring_n3_0" to="ring_3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":ring_n3_0" to="ring_3" fromLane="1" toLane="1" dir="s" state="M"/>

</net>
