version: 1
description: quiet, precise librarian voice, two rows of blocks (user at the robot's right); make a tower of three on a base, count, bottom question, each next to, right behind
scene: {file: scenes/s10_blocks_right.json}
grounder: auto
policy: pomdp
turns:
  - user: Could you make a tower out of the three red blocks, please, on top of the big blue one?
    expect: {after: {moved: [2, 4, 6], unmoved: [1, 3, 5, 7, 8, 9], held: null}}
  - user: How many blocks tall is that tower now, counting the blue one?
    expect: {asks: false, says: "4"}
  - user: And what is at the very bottom of it?
    expect: {asks: false, says: blue}
  - user: Now put each green block right next to the yellow one, please.
    expect: {after: {next_to: [[1, 3], [7, 3]], moved: [1, 7], unmoved: [3, 5, 8], held: null}}
  - user: Finally, the orange block, right behind the yellow one.
    expect: {after: {behind: [[9, 3]], next_to: [[9, 3]], moved: [9], unmoved: [3], held: null}}
