version: 1
description: nurse voice, kitchen table (user behind the robot); hand me, put it next to, one left one right, nearest question, two balls in the bowl
scene: {file: scenes/s10_kitchen_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: Could you hand me the red can, please?
    expect: {asks: false, after: {moved: [8], unmoved: [1, 2, 3, 4, 5, 6, 7, 9]}}
  - user: Thank you. Now set it down right next to the green bottle.
    expect: {after: {next_to: [[8, 9]], unmoved: [9], held: null}}
  - user: Next, the duck on the bottle's left and the green mug on its right, please.
    expect: {after: {left_of: [[7, 9]], right_of: [[5, 9]], moved: [5, 7], unmoved: [9], held: null}}
  - user: Which mug is nearest to me now?
    expect: {asks: false, says: green}
  - user: Lovely. Last thing, pop the blue ball and the yellow ball into the bowl.
    expect: {after: {rests_on: [[3, 1], [4, 1]], unmoved: [1, 2, 6], held: null}}
