; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n05-o06-p0-c3-s10513  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 5  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=10513, speed=0.4
(define (problem s3o_tidy_capacity-k1)
  (:domain s3o_tidy_capacity)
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
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc01)
    (at o_obj06 l_loc03)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc02)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 395)
    (= (travel l_loc01 l_loc03) 439)
    (= (travel l_loc01 l_loc04) 426)
    (= (travel l_loc01 l_start) 265)
    (= (travel l_loc02 l_loc01) 395)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 465)
    (= (travel l_loc02 l_loc04) 426)
    (= (travel l_loc02 l_start) 335)
    (= (travel l_loc03 l_loc01) 439)
    (= (travel l_loc03 l_loc02) 465)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 244)
    (= (travel l_loc03 l_start) 410)
    (= (travel l_loc04 l_loc01) 426)
    (= (travel l_loc04 l_loc02) 426)
    (= (travel l_loc04 l_loc03) 244)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_start) 388)
    (= (travel l_start l_loc01) 265)
    (= (travel l_start l_loc02) 335)
    (= (travel l_start l_loc03) 410)
    (= (travel l_start l_loc04) 388)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06)))
  (:metric minimize (total-cost)))
