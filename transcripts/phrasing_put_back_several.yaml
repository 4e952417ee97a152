version: 1
description: >
  "them" and "both of them" after moves made by separate commands, and after a swap (one waits aside
  while the other goes back), and "..., and the purple lego as well": each goes back to where it stood.
scene: {file: scenes/phrasing_toys.json}
grounder: auto
policy: pomdp
turns:
  - user: move the green lego next to the bowl
    expect: {after: {next_to: [[8, 5]], held: null}}
  - user: put the purple lego next to the duck
    expect: {after: {next_to: [[9, 7]], held: null}}
  - user: nope, put them back how they were
    expect: {after: {unmoved: [8, 9], held: null}}
  - user: give me the green can and the orange can
    expect: {after: {moved: [3, 4], held: null}}
  - user: ok put both of them back where they were
    expect: {after: {unmoved: [3, 4, 8, 9], held: null}}
  - user: swap the green can and the orange can
    expect: {after: {moved: [3, 4], held: null}}
  - user: hmm, put them back how they were
    expect: {says: "aside for a moment", after: {unmoved: [3, 4, 8, 9], held: null}}
  - user: move the duck next to the bowl, and the purple lego too
    expect: {after: {next_to: [[7, 5], [9, 5]], held: null}}
  - user: now put the duck back where it was, and the purple lego as well
    expect: {after: {unmoved: [7, 9], held: null}}
