# One swarmplan message (swarm/Messages.hpp) broadcast between rovers on the shared bus topic.
# kind selects the variant; the fields it does not use are zero. Field frame, m, rad.
uint8 POSE=0
uint8 VISITED=1
uint8 OBSTACLE=2
uint8 PICKUP=3
uint8 CUBE_SIGHTING=4
uint8 CUBE_LEFT=5
uint8 CLAIM=6
uint8 ROLE_CHANGE=7
uint8 PART_DONE=8
uint8 CALIBRATION=9
int32 sender     # RoverId of the sender (its index in the swarm)
time sent        # when it was sent (the sender's clock)
uint8 kind
float64 x        # point, or pose position
float64 y
float64 yaw      # POSE heading; CALIBRATION compass offset (the field's heading in the compass frame)
int32 value      # CUBE_SIGHTING count, CLAIM task, ROLE_CHANGE role, PART_DONE part
