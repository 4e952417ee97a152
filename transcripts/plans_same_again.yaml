version: 1
description: >
  The last command again on other objects, said many ways: "do that again with X", "same
  again with X", "repeat that with X", "and X", "now X as well"; "the same with A and B" is
  one move each. After a pick, "now the 9" picks that one (the hand must be empty).
scene: {file: scenes/labels_names.json}
grounder: auto
policy: pomdp
turns:
  - user: put the pepsi next to the duck
    expect: {picks: 3, after: {next_to: [[3, 9]]}}
  - user: do that again with the lipton
    expect: {picks: 4, after: {next_to: [[4, 9]], held: null}}
  - user: undo
    expect: {says: "Undone"}
  - user: repeat that with the tom mug
    expect: {picks: 2, after: {next_to: [[2, 9]], held: null}}
  - user: and the 9 as well
    expect: {picks: 8, after: {next_to: [[8, 9]], held: null}}
  - user: pick up block 4
    expect: {picks: 7}
  - user: put it down
    expect: {after: {held: null}}
  - user: now the 9
    expect: {picks: 8, after: {held: 8}}
