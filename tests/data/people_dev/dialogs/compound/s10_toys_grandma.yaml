version: 1
description: grandparent voice, toys (user at the robot's left); closest-to question, that one and another into the bowl, put it down near me, swap, undo
scene: {file: scenes/s10_toys_left.json}
grounder: auto
policy: pomdp
turns:
  - user: Which ball is closest to the teddy bear, dear?
    expect: {asks: false, says: blue, after: {unmoved: [1, 2, 3, 4, 5, 6, 7, 8, 9]}}
  - user: Lovely. Now pop that one in the blue bowl, and the red ball too.
    expect: {after: {rests_on: [[6, 7], [4, 7]], unmoved: [1, 5, 7], held: null}}
  - user: And the green ball, would you bring it over and put it down near me?
    expect: {after: {moved: [5], in_front_of: [[5, 1], [5, 7]], rests_on: [[6, 7], [4, 7]], held: null}}
  - user: Now swap the two lego bricks round, please.
    expect: {after: {left_of: [[8, 9]], moved: [8, 9], held: null}}
  - user: Oh dear, no, I liked them how they were. Undo that.
    expect: {after: {unmoved: [8, 9], right_of: [[8, 9]], held: null}}
