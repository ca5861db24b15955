; s3o bench generate: family tidy-both, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n03-o03-p1-c3-s20317  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 3  goal objects: 3
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=20317, speed=0.4
(define (problem s3o_tidy_both-k1)
  (:domain s3o_tidy_both)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc01)
    (to-collect o_obj02)
    (to-collect o_obj03)
    (to-place o_obj01)
    (target o_obj01 l_loc01)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (drop-off l_loc02)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 354)
    (= (travel l_loc01 l_start) 412)
    (= (travel l_loc02 l_loc01) 354)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_start) 352)
    (= (travel l_start l_loc01) 412)
    (= (travel l_start l_loc02) 352)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj02) (inhand o_obj03) (placed o_obj01)))
  (:metric minimize (total-cost)))
