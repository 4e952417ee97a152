version: 1
description: non-native speaker, two towers and a row (user behind the robot); tower to tower, count, swap in the row, what is on top of, end of the row
scene: {file: scenes/s10_towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: please, you take the blue block from left tower and you put on top of the other tower
    expect: {places: {object: 3, onto: 5}, after: {rests_on: [[3, 5], [5, 4], [2, 1]], unmoved: [1, 2, 4, 5, 6, 7, 8, 9, 10], held: null}}
  - user: now how many block is in the right tower?
    expect: {asks: false, says: "3"}
  - user: ok. the orange one and the purple one in the row, you change their places
    expect: {after: {left_of: [[8, 7]], moved: [7, 8], unmoved: [6, 9], held: null}}
  - user: what block is on top of red one?
    expect: {asks: false, says: green}
  - user: put the big brown block at end of the row, on right side
    expect: {after: {right_of: [[10, 9]], next_to: [[10, 9]], moved: [10], unmoved: [9], held: null}}
