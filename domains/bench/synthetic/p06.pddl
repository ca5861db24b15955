; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n05-3  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 5  goal objects: 6
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=507, speed=0.4
(define (problem s3o_synthetic-k1)
  (:domain s3o_synthetic)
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
  )
  (:init
    (robot-at l_start)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc03)
    (at o_obj04 l_loc04)
    (at o_obj05 l_loc03)
    (at o_obj06 l_loc04)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 376)
    (= (travel l_loc01 l_loc03) 281)
    (= (travel l_loc01 l_loc04) 293)
    (= (travel l_loc01 l_start) 305)
    (= (travel l_loc02 l_loc01) 376)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_loc03) 340)
    (= (travel l_loc02 l_loc04) 405)
    (= (travel l_loc02 l_start) 272)
    (= (travel l_loc03 l_loc01) 281)
    (= (travel l_loc03 l_loc02) 340)
    (= (travel l_loc03 l_loc03) 0)
    (= (travel l_loc03 l_loc04) 265)
    (= (travel l_loc03 l_start) 276)
    (= (travel l_loc04 l_loc01) 293)
    (= (travel l_loc04 l_loc02) 405)
    (= (travel l_loc04 l_loc03) 265)
    (= (travel l_loc04 l_loc04) 0)
    (= (travel l_loc04 l_start) 340)
    (= (travel l_start l_loc01) 305)
    (= (travel l_start l_loc02) 272)
    (= (travel l_start l_loc03) 276)
    (= (travel l_start l_loc04) 340)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03) (inhand o_obj04) (inhand o_obj05) (inhand o_obj06)))
  (:metric minimize (total-cost)))
