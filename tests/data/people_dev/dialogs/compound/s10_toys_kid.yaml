version: 1
description: kid voice, toys (user at the robot's left); next to, count, two balls into the bowl, where the other one was, next to it
scene: {file: scenes/s10_toys_left.json}
grounder: auto
policy: pomdp
turns:
  - user: can u put the teddy next to the white duck
    expect: {after: {next_to: [[1, 3]], moved: [1], unmoved: [3], held: null}}
  - user: how many balls r there
    expect: {asks: false, says: "3"}
  - user: put the red ball and the green ball in the bowl!!
    expect: {after: {rests_on: [[4, 7], [5, 7]], unmoved: [6, 7], held: null}}
  - user: now put the blue ball where the red ball was before
    expect: {places: {object: 6, near: [0.50, 0.05]}, after: {held: null}}
  - user: put the little duck right next to it
    expect: {after: {next_to: [[2, 6]], moved: [2], held: null}}
