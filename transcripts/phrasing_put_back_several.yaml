version: 1
description: >
  "them" and "both of them" after moves made by separate commands: each goes back to where it stood.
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
