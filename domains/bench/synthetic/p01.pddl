; s3o bench generate: family synthetic, seed 0, sizes 3,5,7,9,12,16,20,24,30,40, per-size 3
; PDDL problem written by s3o (s3o_compile.emit)
; scene: synthetic-n03-1  sha256: 0000000000000000000000000000000000000000000000000000000000000000
; partition rank: 1  locations: 3  goal objects: 3
; costs: integer tenths of a second; pickup cost 50
; parameters: delta=5.0, gamma=20.0, seed=303, speed=0.4
(define (problem s3o_synthetic-k1)
  (:domain s3o_synthetic)
  (:objects
    l_loc01 - location
    l_loc02 - location
    l_start - location
    o_obj01 - item
    o_obj02 - item
    o_obj03 - item
  )
  (:init
    (robot-at l_start)
    (at o_obj01 l_loc01)
    (at o_obj02 l_loc02)
    (at o_obj03 l_loc02)
    (= (travel l_loc01 l_loc01) 0)
    (= (travel l_loc01 l_loc02) 242)
    (= (travel l_loc01 l_start) 353)
    (= (travel l_loc02 l_loc01) 242)
    (= (travel l_loc02 l_loc02) 0)
    (= (travel l_loc02 l_start) 369)
    (= (travel l_start l_loc01) 353)
    (= (travel l_start l_loc02) 369)
    (= (travel l_start l_start) 0)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_obj01) (inhand o_obj02) (inhand o_obj03)))
  (:metric minimize (total-cost)))
