version: 1
description: student behind the robot gathering the cans at the bowl, swapping two legos, undoing, and putting things back
scene: {file: scenes/desk_behind.json}
grounder: auto
policy: pomdp
turns:
  - user: first put every can next to the bowl, then stand the bottle between the two mugs
    expect:
      after: {next_to: [[3, 6], [4, 6]], right_of: [[5, 1]], left_of: [[5, 2]], moved: [3, 4, 5], unmoved: [1, 2, 6], held: null}
  - user: swap the yellow lego with the blue one
    expect:
      after: {in_front_of: [[9, 7]], moved: [7, 9], unmoved: [8], held: null}
  - user: undo the swap
    expect:
      after: {unmoved: [7, 9], in_front_of: [[7, 9]], held: null}
  - user: now put the two cans back where they were, and the bottle as well
    expect:
      after: {unmoved: [3, 4, 5], on_table: [3, 4, 5], held: null}
