version: 1
description: chef voice, kitchen table (user behind the robot); every ball in the bowl, count, beside, take one out near me, left/right of the bottle
scene: {file: scenes/s10_kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "Right, mise en place: every ball goes in the bowl."
    expect: {after: {rests_on: [[2, 1], [3, 1], [4, 1]], unmoved: [1, 5, 6, 7, 8, 9], held: null}}
  - user: Good. How many balls in the bowl now?
    expect: {asks: false, says: "3"}
  - user: Take the green mug and set it down beside the blue mug.
    expect: {after: {next_to: [[5, 6]], moved: [5], unmoved: [6, 9], held: null}}
  - user: Now fish the red ball back out of the bowl and put it down near me.
    expect: {after: {moved: [2], in_front_of: [[2, 1]], rests_on: [[3, 1], [4, 1]], held: null}}
  - user: Last bit. The red can goes on the left of the bottle, the duck on the right of it.
    expect: {after: {left_of: [[8, 9]], right_of: [[7, 9]], moved: [7, 8], unmoved: [9], held: null}}
