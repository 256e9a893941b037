# A corridor of cells: 1000 vehicles in 100 platoons over 10 base stations.
# Written by scripts/make-corridor.py; edit that and run it again.
# 10 base stations every 2 km along the 20 km highway, 100
# platoons of 10 in its three lanes. Each vehicle is served by one cell
# at a time and hands over as it drives (network.cells, docs/method.md 1.7);
# the cells are joined by a wired backhaul, so a flow whose two ends are in
# different cells travels uplink, backhaul, downlink.
name: corridor
description: 100 platoons of ten over ten cells along 20 km, with handover and backhaul.
seed: 1
steps: 200
step_length_s: 0.3

sumo:
  network: ../sumo_networks/highway/highway.net.xml
  route: [hw]

platoons:
  - id: p0
    lane: 0
    leader_position_m: 17500
    cruise_speed_mps: 25
    vehicles:
      - id: p0v1
      - id: p0v2
      - id: p0v3
      - id: p0v4
      - id: p0v5
      - id: p0v6
      - id: p0v7
      - id: p0v8
      - id: p0v9
      - id: p0v10
  - id: p1
    lane: 1
    leader_position_m: 17480
    cruise_speed_mps: 25
    vehicles:
      - id: p1v1
      - id: p1v2
      - id: p1v3
      - id: p1v4
      - id: p1v5
      - id: p1v6
      - id: p1v7
      - id: p1v8
      - id: p1v9
      - id: p1v10
  - id: p2
    lane: 2
    leader_position_m: 17460
    cruise_speed_mps: 25
    vehicles:
      - id: p2v1
      - id: p2v2
      - id: p2v3
      - id: p2v4
      - id: p2v5
      - id: p2v6
      - id: p2v7
      - id: p2v8
      - id: p2v9
      - id: p2v10
  - id: p3
    lane: 0
    leader_position_m: 17000
    cruise_speed_mps: 25
    vehicles:
      - id: p3v1
      - id: p3v2
      - id: p3v3
      - id: p3v4
      - id: p3v5
      - id: p3v6
      - id: p3v7
      - id: p3v8
      - id: p3v9
      - id: p3v10
  - id: p4
    lane: 1
    leader_position_m: 16980
    cruise_speed_mps: 25
    vehicles:
      - id: p4v1
      - id: p4v2
      - id: p4v3
      - id: p4v4
      - id: p4v5
      - id: p4v6
      - id: p4v7
      - id: p4v8
      - id: p4v9
      - id: p4v10
  - id: p5
    lane: 2
    leader_position_m: 16960
    cruise_speed_mps: 25
    vehicles:
      - id: p5v1
      - id: p5v2
      - id: p5v3
      - id: p5v4
      - id: p5v5
      - id: p5v6
      - id: p5v7
      - id: p5v8
      - id: p5v9
      - id: p5v10
  - id: p6
    lane: 0
    leader_position_m: 16500
    cruise_speed_mps: 25
    vehicles:
      - id: p6v1
      - id: p6v2
      - id: p6v3
      - id: p6v4
      - id: p6v5
      - id: p6v6
      - id: p6v7
      - id: p6v8
      - id: p6v9
      - id: p6v10
  - id: p7
    lane: 1
    leader_position_m: 16480
    cruise_speed_mps: 25
    vehicles:
      - id: p7v1
      - id: p7v2
      - id: p7v3
      - id: p7v4
      - id: p7v5
      - id: p7v6
      - id: p7v7
      - id: p7v8
      - id: p7v9
      - id: p7v10
  - id: p8
    lane: 2
    leader_position_m: 16460
    cruise_speed_mps: 25
    vehicles:
      - id: p8v1
      - id: p8v2
      - id: p8v3
      - id: p8v4
      - id: p8v5
      - id: p8v6
      - id: p8v7
      - id: p8v8
      - id: p8v9
      - id: p8v10
  - id: p9
    lane: 0
    leader_position_m: 16000
    cruise_speed_mps: 25
    vehicles:
      - id: p9v1
      - id: p9v2
      - id: p9v3
      - id: p9v4
      - id: p9v5
      - id: p9v6
      - id: p9v7
      - id: p9v8
      - id: p9v9
      - id: p9v10
  - id: p10
    lane: 1
    leader_position_m: 15980
    cruise_speed_mps: 25
    vehicles:
      - id: p10v1
      - id: p10v2
      - id: p10v3
      - id: p10v4
      - id: p10v5
      - id: p10v6
      - id: p10v7
      - id: p10v8
      - id: p10v9
      - id: p10v10
  - id: p11
    lane: 2
    leader_position_m: 15960
    cruise_speed_mps: 25
    vehicles:
      - id: p11v1
      - id: p11v2
      - id: p11v3
      - id: p11v4
      - id: p11v5
      - id: p11v6
      - id: p11v7
      - id: p11v8
      - id: p11v9
      - id: p11v10
  - id: p12
    lane: 0
    leader_position_m: 15500
    cruise_speed_mps: 25
    vehicles:
      - id: p12v1
      - id: p12v2
      - id: p12v3
      - id: p12v4
      - id: p12v5
      - id: p12v6
      - id: p12v7
      - id: p12v8
      - id: p12v9
      - id: p12v10
  - id: p13
    lane: 1
    leader_position_m: 15480
    cruise_speed_mps: 25
    vehicles:
      - id: p13v1
      - id: p13v2
      - id: p13v3
      - id: p13v4
      - id: p13v5
      - id: p13v6
      - id: p13v7
      - id: p13v8
      - id: p13v9
      - id: p13v10
  - id: p14
    lane: 2
    leader_position_m: 15460
    cruise_speed_mps: 25
    vehicles:
      - id: p14v1
      - id: p14v2
      - id: p14v3
      - id: p14v4
      - id: p14v5
      - id: p14v6
      - id: p14v7
      - id: p14v8
      - id: p14v9
      - id: p14v10
  - id: p15
    lane: 0
    leader_position_m: 15000
    cruise_speed_mps: 25
    vehicles:
      - id: p15v1
      - id: p15v2
      - id: p15v3
      - id: p15v4
      - id: p15v5
      - id: p15v6
      - id: p15v7
      - id: p15v8
      - id: p15v9
      - id: p15v10
  - id: p16
    lane: 1
    leader_position_m: 14980
    cruise_speed_mps: 25
    vehicles:
      - id: p16v1
      - id: p16v2
      - id: p16v3
      - id: p16v4
      - id: p16v5
      - id: p16v6
      - id: p16v7
      - id: p16v8
      - id: p16v9
      - id: p16v10
  - id: p17
    lane: 2
    leader_position_m: 14960
    cruise_speed_mps: 25
    vehicles:
      - id: p17v1
      - id: p17v2
      - id: p17v3
      - id: p17v4
      - id: p17v5
      - id: p17v6
      - id: p17v7
      - id: p17v8
      - id: p17v9
      - id: p17v10
  - id: p18
    lane: 0
    leader_position_m: 14500
    cruise_speed_mps: 25
    vehicles:
      - id: p18v1
      - id: p18v2
      - id: p18v3
      - id: p18v4
      - id: p18v5
      - id: p18v6
      - id: p18v7
      - id: p18v8
      - id: p18v9
      - id: p18v10
  - id: p19
    lane: 1
    leader_position_m: 14480
    cruise_speed_mps: 25
    vehicles:
      - id: p19v1
      - id: p19v2
      - id: p19v3
      - id: p19v4
      - id: p19v5
      - id: p19v6
      - id: p19v7
      - id: p19v8
      - id: p19v9
      - id: p19v10
  - id: p20
    lane: 2
    leader_position_m: 14460
    cruise_speed_mps: 25
    vehicles:
      - id: p20v1
      - id: p20v2
      - id: p20v3
      - id: p20v4
      - id: p20v5
      - id: p20v6
      - id: p20v7
      - id: p20v8
      - id: p20v9
      - id: p20v10
  - id: p21
    lane: 0
    leader_position_m: 14000
    cruise_speed_mps: 25
    vehicles:
      - id: p21v1
      - id: p21v2
      - id: p21v3
      - id: p21v4
      - id: p21v5
      - id: p21v6
      - id: p21v7
      - id: p21v8
      - id: p21v9
      - id: p21v10
  - id: p22
    lane: 1
    leader_position_m: 13980
    cruise_speed_mps: 25
    vehicles:
      - id: p22v1
      - id: p22v2
      - id: p22v3
      - id: p22v4
      - id: p22v5
      - id: p22v6
      - id: p22v7
      - id: p22v8
      - id: p22v9
      - id: p22v10
  - id: p23
    lane: 2
    leader_position_m: 13960
    cruise_speed_mps: 25
    vehicles:
      - id: p23v1
      - id: p23v2
      - id: p23v3
      - id: p23v4
      - id: p23v5
      - id: p23v6
      - id: p23v7
      - id: p23v8
      - id: p23v9
      - id: p23v10
  - id: p24
    lane: 0
    leader_position_m: 13500
    cruise_speed_mps: 25
    vehicles:
      - id: p24v1
      - id: p24v2
      - id: p24v3
      - id: p24v4
      - id: p24v5
      - id: p24v6
      - id: p24v7
      - id: p24v8
      - id: p24v9
      - id: p24v10
  - id: p25
    lane: 1
    leader_position_m: 13480
    cruise_speed_mps: 25
    vehicles:
      - id: p25v1
      - id: p25v2
      - id: p25v3
      - id: p25v4
      - id: p25v5
      - id: p25v6
      - id: p25v7
      - id: p25v8
      - id: p25v9
      - id: p25v10
  - id: p26
    lane: 2
    leader_position_m: 13460
    cruise_speed_mps: 25
    vehicles:
      - id: p26v1
      - id: p26v2
      - id: p26v3
      - id: p26v4
      - id: p26v5
      - id: p26v6
      - id: p26v7
      - id: p26v8
      - id: p26v9
      - id: p26v10
  - id: p27
    lane: 0
    leader_position_m: 13000
    cruise_speed_mps: 25
    vehicles:
      - id: p27v1
      - id: p27v2
      - id: p27v3
      - id: p27v4
      - id: p27v5
      - id: p27v6
      - id: p27v7
      - id: p27v8
      - id: p27v9
      - id: p27v10
  - id: p28
    lane: 1
    leader_position_m: 12980
    cruise_speed_mps: 25
    vehicles:
      - id: p28v1
      - id: p28v2
      - id: p28v3
      - id: p28v4
      - id: p28v5
      - id: p28v6
      - id: p28v7
      - id: p28v8
      - id: p28v9
      - id: p28v10
  - id: p29
    lane: 2
    leader_position_m: 12960
    cruise_speed_mps: 25
    vehicles:
      - id: p29v1
      - id: p29v2
      - id: p29v3
      - id: p29v4
      - id: p29v5
      - id: p29v6
      - id: p29v7
      - id: p29v8
      - id: p29v9
      - id: p29v10
  - id: p30
    lane: 0
    leader_position_m: 12500
    cruise_speed_mps: 25
    vehicles:
      - id: p30v1
      - id: p30v2
      - id: p30v3
      - id: p30v4
      - id: p30v5
      - id: p30v6
      - id: p30v7
      - id: p30v8
      - id: p30v9
      - id: p30v10
  - id: p31
    lane: 1
    leader_position_m: 12480
    cruise_speed_mps: 25
    vehicles:
      - id: p31v1
      - id: p31v2
      - id: p31v3
      - id: p31v4
      - id: p31v5
      - id: p31v6
      - id: p31v7
      - id: p31v8
      - id: p31v9
      - id: p31v10
  - id: p32
    lane: 2
    leader_position_m: 12460
    cruise_speed_mps: 25
    vehicles:
      - id: p32v1
      - id: p32v2
      - id: p32v3
      - id: p32v4
      - id: p32v5
      - id: p32v6
      - id: p32v7
      - id: p32v8
      - id: p32v9
      - id: p32v10
  - id: p33
    lane: 0
    leader_position_m: 12000
    cruise_speed_mps: 25
    vehicles:
      - id: p33v1
      - id: p33v2
      - id: p33v3
      - id: p33v4
      - id: p33v5
      - id: p33v6
      - id: p33v7
      - id: p33v8
      - id: p33v9
      - id: p33v10
  - id: p34
    lane: 1
    leader_position_m: 11980
    cruise_speed_mps: 25
    vehicles:
      - id: p34v1
      - id: p34v2
      - id: p34v3
      - id: p34v4
      - id: p34v5
      - id: p34v6
      - id: p34v7
      - id: p34v8
      - id: p34v9
      - id: p34v10
  - id: p35
    lane: 2
    leader_position_m: 11960
    cruise_speed_mps: 25
    vehicles:
      - id: p35v1
      - id: p35v2
      - id: p35v3
      - id: p35v4
      - id: p35v5
      - id: p35v6
      - id: p35v7
      - id: p35v8
      - id: p35v9
      - id: p35v10
  - id: p36
    lane: 0
    leader_position_m: 11500
    cruise_speed_mps: 25
    vehicles:
      - id: p36v1
      - id: p36v2
      - id: p36v3
      - id: p36v4
      - id: p36v5
      - id: p36v6
      - id: p36v7
      - id: p36v8
      - id: p36v9
      - id: p36v10
  - id: p37
    lane: 1
    leader_position_m: 11480
    cruise_speed_mps: 25
    vehicles:
      - id: p37v1
      - id: p37v2
      - id: p37v3
      - id: p37v4
      - id: p37v5
      - id: p37v6
      - id: p37v7
      - id: p37v8
      - id: p37v9
      - id: p37v10
  - id: p38
    lane: 2
    leader_position_m: 11460
    cruise_speed_mps: 25
    vehicles:
      - id: p38v1
      - id: p38v2
      - id: p38v3
      - id: p38v4
      - id: p38v5
      - id: p38v6
      - id: p38v7
      - id: p38v8
      - id: p38v9
      - id: p38v10
  - id: p39
    lane: 0
    leader_position_m: 11000
    cruise_speed_mps: 25
    vehicles:
      - id: p39v1
      - id: p39v2
      - id: p39v3
      - id: p39v4
      - id: p39v5
      - id: p39v6
      - id: p39v7
      - id: p39v8
      - id: p39v9
      - id: p39v10
  - id: p40
    lane: 1
    leader_position_m: 10980
    cruise_speed_mps: 25
    vehicles:
      - id: p40v1
      - id: p40v2
      - id: p40v3
      - id: p40v4
      - id: p40v5
      - id: p40v6
      - id: p40v7
      - id: p40v8
      - id: p40v9
      - id: p40v10
  - id: p41
    lane: 2
    leader_position_m: 10960
    cruise_speed_mps: 25
    vehicles:
      - id: p41v1
      - id: p41v2
      - id: p41v3
      - id: p41v4
      - id: p41v5
      - id: p41v6
      - id: p41v7
      - id: p41v8
      - id: p41v9
      - id: p41v10
  - id: p42
    lane: 0
    leader_position_m: 10500
    cruise_speed_mps: 25
    vehicles:
      - id: p42v1
      - id: p42v2
      - id: p42v3
      - id: p42v4
      - id: p42v5
      - id: p42v6
      - id: p42v7
      - id: p42v8
      - id: p42v9
      - id: p42v10
  - id: p43
    lane: 1
    leader_position_m: 10480
    cruise_speed_mps: 25
    vehicles:
      - id: p43v1
      - id: p43v2
      - id: p43v3
      - id: p43v4
      - id: p43v5
      - id: p43v6
      - id: p43v7
      - id: p43v8
      - id: p43v9
      - id: p43v10
  - id: p44
    lane: 2
    leader_position_m: 10460
    cruise_speed_mps: 25
    vehicles:
      - id: p44v1
      - id: p44v2
      - id: p44v3
      - id: p44v4
      - id: p44v5
      - id: p44v6
      - id: p44v7
      - id: p44v8
      - id: p44v9
      - id: p44v10
  - id: p45
    lane: 0
    leader_position_m: 10000
    cruise_speed_mps: 25
    vehicles:
      - id: p45v1
      - id: p45v2
      - id: p45v3
      - id: p45v4
      - id: p45v5
      - id: p45v6
      - id: p45v7
      - id: p45v8
      - id: p45v9
      - id: p45v10
  - id: p46
    lane: 1
    leader_position_m: 9980
    cruise_speed_mps: 25
    vehicles:
      - id: p46v1
      - id: p46v2
      - id: p46v3
      - id: p46v4
      - id: p46v5
      - id: p46v6
      - id: p46v7
      - id: p46v8
      - id: p46v9
      - id: p46v10
  - id: p47
    lane: 2
    leader_position_m: 9960
    cruise_speed_mps: 25
    vehicles:
      - id: p47v1
      - id: p47v2
      - id: p47v3
      - id: p47v4
      - id: p47v5
      - id: p47v6
      - id: p47v7
      - id: p47v8
      - id: p47v9
      - id: p47v10
  - id: p48
    lane: 0
    leader_position_m: 9500
    cruise_speed_mps: 25
    vehicles:
      - id: p48v1
      - id: p48v2
      - id: p48v3
      - id: p48v4
      - id: p48v5
      - id: p48v6
      - id: p48v7
      - id: p48v8
      - id: p48v9
      - id: p48v10
  - id: p49
    lane: 1
    leader_position_m: 9480
    cruise_speed_mps: 25
    vehicles:
      - id: p49v1
      - id: p49v2
      - id: p49v3
      - id: p49v4
      - id: p49v5
      - id: p49v6
      - id: p49v7
      - id: p49v8
      - id: p49v9
      - id: p49v10
  - id: p50
    lane: 2
    leader_position_m: 9460
    cruise_speed_mps: 25
    vehicles:
      - id: p50v1
      - id: p50v2
      - id: p50v3
      - id: p50v4
      - id: p50v5
      - id: p50v6
      - id: p50v7
      - id: p50v8
      - id: p50v9
      - id: p50v10
  - id: p51
    lane: 0
    leader_position_m: 9000
    cruise_speed_mps: 25
    vehicles:
      - id: p51v1
      - id: p51v2
      - id: p51v3
      - id: p51v4
      - id: p51v5
      - id: p51v6
      - id: p51v7
      - id: p51v8
      - id: p51v9
      - id: p51v10
  - id: p52
    lane: 1
    leader_position_m: 8980
    cruise_speed_mps: 25
    vehicles:
      - id: p52v1
      - id: p52v2
      - id: p52v3
      - id: p52v4
      - id: p52v5
      - id: p52v6
      - id: p52v7
      - id: p52v8
      - id: p52v9
      - id: p52v10
  - id: p53
    lane: 2
    leader_position_m: 8960
    cruise_speed_mps: 25
    vehicles:
      - id: p53v1
      - id: p53v2
      - id: p53v3
      - id: p53v4
      - id: p53v5
      - id: p53v6
      - id: p53v7
      - id: p53v8
      - id: p53v9
      - id: p53v10
  - id: p54
    lane: 0
    leader_position_m: 8500
    cruise_speed_mps: 25
    vehicles:
      - id: p54v1
      - id: p54v2
      - id: p54v3
      - id: p54v4
      - id: p54v5
      - id: p54v6
      - id: p54v7
      - id: p54v8
      - id: p54v9
      - id: p54v10
  - id: p55
    lane: 1
    leader_position_m: 8480
    cruise_speed_mps: 25
    vehicles:
      - id: p55v1
      - id: p55v2
      - id: p55v3
      - id: p55v4
      - id: p55v5
      - id: p55v6
      - id: p55v7
      - id: p55v8
      - id: p55v9
      - id: p55v10
  - id: p56
    lane: 2
    leader_position_m: 8460
    cruise_speed_mps: 25
    vehicles:
      - id: p56v1
      - id: p56v2
      - id: p56v3
      - id: p56v4
      - id: p56v5
      - id: p56v6
      - id: p56v7
      - id: p56v8
      - id: p56v9
      - id: p56v10
  - id: p57
    lane: 0
    leader_position_m: 8000
    cruise_speed_mps: 25
    vehicles:
      - id: p57v1
      - id: p57v2
      - id: p57v3
      - id: p57v4
      - id: p57v5
      - id: p57v6
      - id: p57v7
      - id: p57v8
      - id: p57v9
      - id: p57v10
  - id: p58
    lane: 1
    leader_position_m: 7980
    cruise_speed_mps: 25
    vehicles:
      - id: p58v1
      - id: p58v2
      - id: p58v3
      - id: p58v4
      - id: p58v5
      - id: p58v6
      - id: p58v7
      - id: p58v8
      - id: p58v9
      - id: p58v10
  - id: p59
    lane: 2
    leader_position_m: 7960
    cruise_speed_mps: 25
    vehicles:
      - id: p59v1
      - id: p59v2
      - id: p59v3
      - id: p59v4
      - id: p59v5
      - id: p59v6
      - id: p59v7
      - id: p59v8
      - id: p59v9
      - id: p59v10
  - id: p60
    lane: 0
    leader_position_m: 7500
    cruise_speed_mps: 25
    vehicles:
      - id: p60v1
      - id: p60v2
      - id: p60v3
      - id: p60v4
      - id: p60v5
      - id: p60v6
      - id: p60v7
      - id: p60v8
      - id: p60v9
      - id: p60v10
  - id: p61
    lane: 1
    leader_position_m: 7480
    cruise_speed_mps: 25
    vehicles:
      - id: p61v1
      - id: p61v2
      - id: p61v3
      - id: p61v4
      - id: p61v5
      - id: p61v6
      - id: p61v7
      - id: p61v8
      - id: p61v9
      - id: p61v10
  - id: p62
    lane: 2
    leader_position_m: 7460
    cruise_speed_mps: 25
    vehicles:
      - id: p62v1
      - id: p62v2
      - id: p62v3
      - id: p62v4
      - id: p62v5
      - id: p62v6
      - id: p62v7
      - id: p62v8
      - id: p62v9
      - id: p62v10
  - id: p63
    lane: 0
    leader_position_m: 7000
    cruise_speed_mps: 25
    vehicles:
      - id: p63v1
      - id: p63v2
      - id: p63v3
      - id: p63v4
      - id: p63v5
      - id: p63v6
      - id: p63v7
      - id: p63v8
      - id: p63v9
      - id: p63v10
  - id: p64
    lane: 1
    leader_position_m: 6980
    cruise_speed_mps: 25
    vehicles:
      - id: p64v1
      - id: p64v2
      - id: p64v3
      - id: p64v4
      - id: p64v5
      - id: p64v6
      - id: p64v7
      - id: p64v8
      - id: p64v9
      - id: p64v10
  - id: p65
    lane: 2
    leader_position_m: 6960
    cruise_speed_mps: 25
    vehicles:
      - id: p65v1
      - id: p65v2
      - id: p65v3
      - id: p65v4
      - id: p65v5
      - id: p65v6
      - id: p65v7
      - id: p65v8
      - id: p65v9
      - id: p65v10
  - id: p66
    lane: 0
    leader_position_m: 6500
    cruise_speed_mps: 25
    vehicles:
      - id: p66v1
      - id: p66v2
      - id: p66v3
      - id: p66v4
      - id: p66v5
      - id: p66v6
      - id: p66v7
      - id: p66v8
      - id: p66v9
      - id: p66v10
  - id: p67
    lane: 1
    leader_position_m: 6480
    cruise_speed_mps: 25
    vehicles:
      - id: p67v1
      - id: p67v2
      - id: p67v3
      - id: p67v4
      - id: p67v5
      - id: p67v6
      - id: p67v7
      - id: p67v8
      - id: p67v9
      - id: p67v10
  - id: p68
    lane: 2
    leader_position_m: 6460
    cruise_speed_mps: 25
    vehicles:
      - id: p68v1
      - id: p68v2
      - id: p68v3
      - id: p68v4
      - id: p68v5
      - id: p68v6
      - id: p68v7
      - id: p68v8
      - id: p68v9
      - id: p68v10
  - id: p69
    lane: 0
    leader_position_m: 6000
    cruise_speed_mps: 25
    vehicles:
      - id: p69v1
      - id: p69v2
      - id: p69v3
      - id: p69v4
      - id: p69v5
      - id: p69v6
      - id: p69v7
      - id: p69v8
      - id: p69v9
      - id: p69v10
  - id: p70
    lane: 1
    leader_position_m: 5980
    cruise_speed_mps: 25
    vehicles:
      - id: p70v1
      - id: p70v2
      - id: p70v3
      - id: p70v4
      - id: p70v5
      - id: p70v6
      - id: p70v7
      - id: p70v8
      - id: p70v9
      - id: p70v10
  - id: p71
    lane: 2
    leader_position_m: 5960
    cruise_speed_mps: 25
    vehicles:
      - id: p71v1
      - id: p71v2
      - id: p71v3
      - id: p71v4
      - id: p71v5
      - id: p71v6
      - id: p71v7
      - id: p71v8
      - id: p71v9
      - id: p71v10
  - id: p72
    lane: 0
    leader_position_m: 5500
    cruise_speed_mps: 25
    vehicles:
      - id: p72v1
      - id: p72v2
      - id: p72v3
      - id: p72v4
      - id: p72v5
      - id: p72v6
      - id: p72v7
      - id: p72v8
      - id: p72v9
      - id: p72v10
  - id: p73
    lane: 1
    leader_position_m: 5480
    cruise_speed_mps: 25
    vehicles:
      - id: p73v1
      - id: p73v2
      - id: p73v3
      - id: p73v4
      - id: p73v5
      - id: p73v6
      - id: p73v7
      - id: p73v8
      - id: p73v9
      - id: p73v10
  - id: p74
    lane: 2
    leader_position_m: 5460
    cruise_speed_mps: 25
    vehicles:
      - id: p74v1
      - id: p74v2
      - id: p74v3
      - id: p74v4
      - id: p74v5
      - id: p74v6
      - id: p74v7
      - id: p74v8
      - id: p74v9
      - id: p74v10
  - id: p75
    lane: 0
    leader_position_m: 5000
    cruise_speed_mps: 25
    vehicles:
      - id: p75v1
      - id: p75v2
      - id: p75v3
      - id: p75v4
      - id: p75v5
      - id: p75v6
      - id: p75v7
      - id: p75v8
      - id: p75v9
      - id: p75v10
  - id: p76
    lane: 1
    leader_position_m: 4980
    cruise_speed_mps: 25
    vehicles:
      - id: p76v1
      - id: p76v2
      - id: p76v3
      - id: p76v4
      - id: p76v5
      - id: p76v6
      - id: p76v7
      - id: p76v8
      - id: p76v9
      - id: p76v10
  - id: p77
    lane: 2
    leader_position_m: 4960
    cruise_speed_mps: 25
    vehicles:
      - id: p77v1
      - id: p77v2
      - id: p77v3
      - id: p77v4
      - id: p77v5
      - id: p77v6
      - id: p77v7
      - id: p77v8
      - id: p77v9
      - id: p77v10
  - id: p78
    lane: 0
    leader_position_m: 4500
    cruise_speed_mps: 25
    vehicles:
      - id: p78v1
      - id: p78v2
      - id: p78v3
      - id: p78v4
      - id: p78v5
      - id: p78v6
      - id: p78v7
      - id: p78v8
      - id: p78v9
      - id: p78v10
  - id: p79
    lane: 1
    leader_position_m: 4480
    cruise_speed_mps: 25
    vehicles:
      - id: p79v1
      - id: p79v2
      - id: p79v3
      - id: p79v4
      - id: p79v5
      - id: p79v6
      - id: p79v7
      - id: p79v8
      - id: p79v9
      - id: p79v10
  - id: p80
    lane: 2
    leader_position_m: 4460
    cruise_speed_mps: 25
    vehicles:
      - id: p80v1
      - id: p80v2
      - id: p80v3
      - id: p80v4
      - id: p80v5
      - id: p80v6
      - id: p80v7
      - id: p80v8
      - id: p80v9
      - id: p80v10
  - id: p81
    lane: 0
    leader_position_m: 4000
    cruise_speed_mps: 25
    vehicles:
      - id: p81v1
      - id: p81v2
      - id: p81v3
      - id: p81v4
      - id: p81v5
      - id: p81v6
      - id: p81v7
      - id: p81v8
      - id: p81v9
      - id: p81v10
  - id: p82
    lane: 1
    leader_position_m: 3980
    cruise_speed_mps: 25
    vehicles:
      - id: p82v1
      - id: p82v2
      - id: p82v3
      - id: p82v4
      - id: p82v5
      - id: p82v6
      - id: p82v7
      - id: p82v8
      - id: p82v9
      - id: p82v10
  - id: p83
    lane: 2
    leader_position_m: 3960
    cruise_speed_mps: 25
    vehicles:
      - id: p83v1
      - id: p83v2
      - id: p83v3
      - id: p83v4
      - id: p83v5
      - id: p83v6
      - id: p83v7
      - id: p83v8
      - id: p83v9
      - id: p83v10
  - id: p84
    lane: 0
    leader_position_m: 3500
    cruise_speed_mps: 25
    vehicles:
      - id: p84v1
      - id: p84v2
      - id: p84v3
      - id: p84v4
      - id: p84v5
      - id: p84v6
      - id: p84v7
      - id: p84v8
      - id: p84v9
      - id: p84v10
  - id: p85
    lane: 1
    leader_position_m: 3480
    cruise_speed_mps: 25
    vehicles:
      - id: p85v1
      - id: p85v2
      - id: p85v3
      - id: p85v4
      - id: p85v5
      - id: p85v6
      - id: p85v7
      - id: p85v8
      - id: p85v9
      - id: p85v10
  - id: p86
    lane: 2
    leader_position_m: 3460
    cruise_speed_mps: 25
    vehicles:
      - id: p86v1
      - id: p86v2
      - id: p86v3
      - id: p86v4
      - id: p86v5
      - id: p86v6
      - id: p86v7
      - id: p86v8
      - id: p86v9
      - id: p86v10
  - id: p87
    lane: 0
    leader_position_m: 3000
    cruise_speed_mps: 25
    vehicles:
      - id: p87v1
      - id: p87v2
      - id: p87v3
      - id: p87v4
      - id: p87v5
      - id: p87v6
      - id: p87v7
      - id: p87v8
      - id: p87v9
      - id: p87v10
  - id: p88
    lane: 1
    leader_position_m: 2980
    cruise_speed_mps: 25
    vehicles:
      - id: p88v1
      - id: p88v2
      - id: p88v3
      - id: p88v4
      - id: p88v5
      - id: p88v6
      - id: p88v7
      - id: p88v8
      - id: p88v9
      - id: p88v10
  - id: p89
    lane: 2
    leader_position_m: 2960
    cruise_speed_mps: 25
    vehicles:
      - id: p89v1
      - id: p89v2
      - id: p89v3
      - id: p89v4
      - id: p89v5
      - id: p89v6
      - id: p89v7
      - id: p89v8
      - id: p89v9
      - id: p89v10
  - id: p90
    lane: 0
    leader_position_m: 2500
    cruise_speed_mps: 25
    vehicles:
      - id: p90v1
      - id: p90v2
      - id: p90v3
      - id: p90v4
      - id: p90v5
      - id: p90v6
      - id: p90v7
      - id: p90v8
      - id: p90v9
      - id: p90v10
  - id: p91
    lane: 1
    leader_position_m: 2480
    cruise_speed_mps: 25
    vehicles:
      - id: p91v1
      - id: p91v2
      - id: p91v3
      - id: p91v4
      - id: p91v5
      - id: p91v6
      - id: p91v7
      - id: p91v8
      - id: p91v9
      - id: p91v10
  - id: p92
    lane: 2
    leader_position_m: 2460
    cruise_speed_mps: 25
    vehicles:
      - id: p92v1
      - id: p92v2
      - id: p92v3
      - id: p92v4
      - id: p92v5
      - id: p92v6
      - id: p92v7
      - id: p92v8
      - id: p92v9
      - id: p92v10
  - id: p93
    lane: 0
    leader_position_m: 2000
    cruise_speed_mps: 25
    vehicles:
      - id: p93v1
      - id: p93v2
      - id: p93v3
      - id: p93v4
      - id: p93v5
      - id: p93v6
      - id: p93v7
      - id: p93v8
      - id: p93v9
      - id: p93v10
  - id: p94
    lane: 1
    leader_position_m: 1980
    cruise_speed_mps: 25
    vehicles:
      - id: p94v1
      - id: p94v2
      - id: p94v3
      - id: p94v4
      - id: p94v5
      - id: p94v6
      - id: p94v7
      - id: p94v8
      - id: p94v9
      - id: p94v10
  - id: p95
    lane: 2
    leader_position_m: 1960
    cruise_speed_mps: 25
    vehicles:
      - id: p95v1
      - id: p95v2
      - id: p95v3
      - id: p95v4
      - id: p95v5
      - id: p95v6
      - id: p95v7
      - id: p95v8
      - id: p95v9
      - id: p95v10
  - id: p96
    lane: 0
    leader_position_m: 1500
    cruise_speed_mps: 25
    vehicles:
      - id: p96v1
      - id: p96v2
      - id: p96v3
      - id: p96v4
      - id: p96v5
      - id: p96v6
      - id: p96v7
      - id: p96v8
      - id: p96v9
      - id: p96v10
  - id: p97
    lane: 1
    leader_position_m: 1480
    cruise_speed_mps: 25
    vehicles:
      - id: p97v1
      - id: p97v2
      - id: p97v3
      - id: p97v4
      - id: p97v5
      - id: p97v6
      - id: p97v7
      - id: p97v8
      - id: p97v9
      - id: p97v10
  - id: p98
    lane: 2
    leader_position_m: 1460
    cruise_speed_mps: 25
    vehicles:
      - id: p98v1
      - id: p98v2
      - id: p98v3
      - id: p98v4
      - id: p98v5
      - id: p98v6
      - id: p98v7
      - id: p98v8
      - id: p98v9
      - id: p98v10
  - id: p99
    lane: 0
    leader_position_m: 1000
    cruise_speed_mps: 25
    vehicles:
      - id: p99v1
      - id: p99v2
      - id: p99v3
      - id: p99v4
      - id: p99v5
      - id: p99v6
      - id: p99v7
      - id: p99v8
      - id: p99v9
      - id: p99v10

references:
  - vehicle: p0v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p1v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p2v1
    kind: steps
    steps:
      - {step: 10, accel_mps2: 1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p5v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p15v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p25v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p35v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p45v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p55v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p65v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p75v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p85v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}
  - vehicle: p95v1
    kind: steps
    steps:
      - {step: 20, accel_mps2: -1.0, announced_steps_ahead: 0}
      - {step: 30, accel_mps2: 0.0, announced_steps_ahead: 5}

control:
  horizon_steps: 5
  desired_gap_m: 15
  weights: {position: 1, speed: 1, input: 0.1, terminal_scale: 1}
  leader_box_mps2: 1.5

network:
  phi: 0.99
  tau_bar_steps: 4
  horizon_steps: 10
  base_stations:
    - {id: bs1, x_m: 1000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs2, x_m: 3000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs3, x_m: 5000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs4, x_m: 7000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs5, x_m: 9000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs6, x_m: 11000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs7, x_m: 13000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs8, x_m: 15000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs9, x_m: 17000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
    - {id: bs10, x_m: 19000, y_m: 50, receiver_capacity: 150, transmitter_capacity: 150}
  cells: {hysteresis_db: 1, time_to_trigger_steps: 2, interruption_steps: 1}
  backhaul: {capacity: 60, latency_steps: 1, links: neighbours}
  channel:
    model: gilbert_elliott
    p_success_good: 0.998
    p_success_bad: 0.90
    p_good_to_bad: 0.02
    p_bad_to_good: 0.50
    path_loss: {midpoint_m: 1200, width_m: 100}
