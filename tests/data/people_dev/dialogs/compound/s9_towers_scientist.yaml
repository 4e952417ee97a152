version: 1
description: careful scientist asks about towers and builds an ordered column (user behind the robot)
scene: {file: scenes/s9_towers_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: "What is directly on top of the red block?"
    expect: {says: "blue"}
  - user: "And how many green blocks are stacked on the right?"
    expect: {says: "2"}
  - user: "Please move the three small blocks onto the large white block, one at a time, as a single column: orange first, then purple, then pink."
    expect: {after: {rests_on: [[6, 9], [7, 6], [8, 7]], unmoved: [9]}}
  - user: "Now return the pink block to its original location."
    expect: {places: {object: 8, near: [0.62, -0.08]}, after: {rests_on: [[7, 6]]}}
  - user: "Then place the top block of the left tower on the top block of the right tower."
    expect: {places: {object: 3, onto: 5}, after: {rests_on: [[3, 5], [5, 4], [2, 1]]}}
  - user: "How many blocks are in the right tower now?"
    expect: {says: "3"}
