; s3o bench generate: family tidy-capacity, seed 0, sizes 3,4,5,6,8,10,12,16,20,30, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: tidy-n04-o04-p0-c3-s10411  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 4  goal objects: 4
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=10411, speed=0.4
(define (problem s3o_tidy_capacity-k1)
  (:domain s3o_tidy_capacity)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_loc03 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
    o_obj04 - item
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
    (at o_obj04 l_loc01)
    (bin-level lvl0)
    (empty-level lvl0)
    (succ lvl0 lvl1)
    (succ lvl1 lvl2)
    (succ lvl2 lvl3)
    (drop-off l_loc01)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 279)
    (= (travel l_loc01 l_loc03) 328)
    (= (travel l_loc01 l_start) 413)
    (= (travel l_loc02 l_loc01) 279)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 250)
    (= (travel l_loc02 l_start) 441)
    (= (travel l_loc03 l_loc01) 328)
    (= (travel l_loc03 l_loc02) 250)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_start) 463)
    (= (travel l_start l_loc01) 413)
    (= (travel l_start l_loc02) 441)
    (= (travel l_start l_loc03) 463)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04)))
  (:metric minimize (total-cost)))
