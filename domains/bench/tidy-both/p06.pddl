; s3o bench generate: family tidy-both, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n05-o06-p2-c3-s20520  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 5  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=20520, speed=0.4
(define (problem s3o_tidy_both-k1)
  (:domain s3o_tidy_both)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_loc04 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
    o_obj05 - item
    o_obj06 - item
    lvl0 - level
    lvl1 - level
    lvl2 - level
    lvl3 - level
  )
  (:init
    (robot-at l_start)
    (hand-empty)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc02)
    (at o_obj06 l_loc04)
    (to-collect o_obj03)
    (to-collect o_obj04)
    (to-collect o_obj05)
    (to-collect o_obj06)
    (to-place o_obj01)
    (to-place o_obj02)
    (target o_obj01 l_loc01)
    (target o_obj02 l_loc01)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc03)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 403)
    (= (travel l_loc01 l_loc03) 317)
    (= (travel l_loc01 l_loc04) 298)
    (= (travel l_loc01 l_start) 316)
    (= (travel l_loc02 l_loc01) 403)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 433)
    (= (travel l_loc02 l_loc04) 305)
    (= (travel l_loc02 l_start) 311)
    (= (travel l_loc03 l_loc01) 317)
    (= (travel l_loc03 l_loc02) 433)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 347)
    (= (travel l_loc03 l_start) 322)
    (= (travel l_loc04 l_loc01) 298)
    (= (travel l_loc04 l_loc02) 305)
    (= (travel l_loc04 l_loc03) 347)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_start) 246)
    (= (travel l_start l_loc01) 316)
    (= (travel l_start l_loc02) 311)
    (= (travel l_start l_loc03) 322)
    (= (travel l_start l_loc04) 246)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06) (placed o_obj01) (placed o_obj02)))
  (:metric minimize (total-cost)))
