; s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: home-o08-2  sha256: 1ce064dba044050974e62f188a87ec4de5fbc4f44c6b393228c9e5e642f4dd55
; partition rank: 1  locations: 8  goal objects: 8
; costs: integer tenths of a second; pickup cost 50
; parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
(define (problem s3o_homes-k1)
  (:domain s3o_homes)
  (:objects
    l_l1 - location
    l_l2 - location
    l_l3 - location
    l_l4 - location
    l_l5 - location
    l_l6 - location
    l_l7 - location
    l_start - location
    o_item_1 - item
    o_item_2 - item
    o_item_3 - item
    o_item_4 - item
    o_item_5 - item
    o_item_6 - item
    o_item_7 - item
    o_item_8 - item
  )
  (:init
    (robot-at l_start)
    (at o_item_1 l_l1)
    (at o_item_2 l_l2)
    (at o_item_3 l_l3)
    (at o_item_4 l_l4)
    (at o_item_5 l_l5)
    (at o_item_6 l_l6)
    (at o_item_7 l_l2)
    (at o_item_8 l_l7)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 263)
    (= (travel l_l1 l_l3) 332)
    (= (travel l_l1 l_l4) 306)
    (= (travel l_l1 l_l5) 320)
    (= (travel l_l1 l_l6) 272)
    (= (travel l_l1 l_l7) 268)
    (= (travel l_l1 l_start) 323)
    (= (travel l_l2 l_l1) 263)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 378)
    (= (travel l_l2 l_l4) 353)
    (= (travel l_l2 l_l5) 366)
    (= (travel l_l2 l_l6) 318)
    (= (travel l_l2 l_l7) 238)
    (= (travel l_l2 l_start) 369)
    (= (travel l_l3 l_l1) 332)
    (= (travel l_l3 l_l2) 378)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 226)
    (= (travel l_l3 l_l5) 271)
    (= (travel l_l3 l_l6) 260)
    (= (travel l_l3 l_l7) 381)
    (= (travel l_l3 l_start) 241)
    (= (travel l_l4 l_l1) 306)
    (= (travel l_l4 l_l2) 353)
    (= (travel l_l4 l_l3) 226)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 287)
    (= (travel l_l4 l_l6) 235)
    (= (travel l_l4 l_l7) 356)
    (= (travel l_l4 l_start) 260)
    (= (travel l_l5 l_l1) 320)
    (= (travel l_l5 l_l2) 366)
    (= (travel l_l5 l_l3) 271)
    (= (travel l_l5 l_l4) 287)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 295)
    (= (travel l_l5 l_l7) 369)
    (= (travel l_l5 l_start) 234)
    (= (travel l_l6 l_l1) 272)
    (= (travel l_l6 l_l2) 318)
    (= (travel l_l6 l_l3) 260)
    (= (travel l_l6 l_l4) 235)
    (= (travel l_l6 l_l5) 295)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 322)
    (= (travel l_l6 l_start) 295)
    (= (travel l_l7 l_l1) 268)
    (= (travel l_l7 l_l2) 238)
    (= (travel l_l7 l_l3) 381)
    (= (travel l_l7 l_l4) 356)
    (= (travel l_l7 l_l5) 369)
    (= (travel l_l7 l_l6) 322)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_start) 372)
    (= (travel l_start l_l1) 323)
    (= (travel l_start l_l2) 369)
    (= (travel l_start l_l3) 241)
    (= (travel l_start l_l4) 260)
    (= (travel l_start l_l5) 234)
    (= (travel l_start l_l6) 295)
    (= (travel l_start l_l7) 372)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_item_1) (inhand o_item_2) (inhand o_item_3) (inhand o_item_4) (inhand o_item_5) (inhand o_item_6) (inhand o_item_7) (inhand o_item_8)))
  (:metric minimize (total-cost)))
