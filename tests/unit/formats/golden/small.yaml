# nav_msgs/Path: swarmplan rover 0, part 1; field-frame ENU metres (REP-103), orientation along the route
header:
  seq: 0
  stamp:
    secs: 0
    nsecs: 0
  frame_id: "map"
poses:
  - header:
      seq: 0
      stamp:
        secs: 0
        nsecs: 0
      frame_id: "map"
    pose:
      position:
        x: 0.7312
        y: -3.6
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: 0.0
        w: 1.0
  - header:
      seq: 1
      stamp:
        secs: 0
        nsecs: 0
      frame_id: "map"
    pose:
      position:
        x: 5.6
        y: -3.6
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: 0.7071067811865475
        w: 0.7071067811865476
  - header:
      seq: 2
      stamp:
        secs: 0
        nsecs: 0
      frame_id: "map"
    pose:
      position:
        x: 5.6
        y: 3.6
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: 1.0
        w: 6.123233995736766e-17
  - header:
      seq: 3
      stamp:
        secs: 0
        nsecs: 0
      frame_id: "map"
    pose:
      position:
        x: 0.7312
        y: 3.6
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: -0.7071067811865475
        w: 0.7071067811865476
  - header:
      seq: 4
      stamp:
        secs: 0
        nsecs: 0
      frame_id: "map"
    pose:
      position:
        x: 0.7312
        y: 0.123456789
        z: 0.0
      orientation:
        x: 0.0
        y: 0.0
        z: -0.7071067811865475
        w: 0.7071067811865476
