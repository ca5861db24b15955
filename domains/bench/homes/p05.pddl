; s3o bench generate: family homes, seed 0, sizes 3,5,8,12,16,20,30,40,60, per-size 2
; PDDL problem written by s3o (s3o_compile.emit)
; scene: home-o08-1  sha256: 562a446a6edc3af6db6596767a7fb6c5041249f6961f7b0b5542764ccf0d7eaa
; partition rank: 1  locations: 9  goal objects: 8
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
    l_l8 - location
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
    (at o_item_7 l_l7)
    (at o_item_8 l_l8)
    (= (travel l_l1 l_l1) 200)
    (= (travel l_l1 l_l2) 247)
    (= (travel l_l1 l_l3) 355)
    (= (travel l_l1 l_l4) 477)
    (= (travel l_l1 l_l5) 276)
    (= (travel l_l1 l_l6) 387)
    (= (travel l_l1 l_l7) 319)
    (= (travel l_l1 l_l8) 356)
    (= (travel l_l1 l_start) 285)
    (= (travel l_l2 l_l1) 247)
    (= (travel l_l2 l_l2) 200)
    (= (travel l_l2 l_l3) 370)
    (= (travel l_l2 l_l4) 492)
    (= (travel l_l2 l_l5) 311)
    (= (travel l_l2 l_l6) 423)
    (= (travel l_l2 l_l7) 334)
    (= (travel l_l2 l_l8) 370)
    (= (travel l_l2 l_start) 322)
    (= (travel l_l3 l_l1) 355)
    (= (travel l_l3 l_l2) 370)
    (= (travel l_l3 l_l3) 200)
    (= (travel l_l3 l_l4) 421)
    (= (travel l_l3 l_l5) 419)
    (= (travel l_l3 l_l6) 530)
    (= (travel l_l3 l_l7) 268)
    (= (travel l_l3 l_l8) 231)
    (= (travel l_l3 l_start) 428)
    (= (travel l_l4 l_l1) 477)
    (= (travel l_l4 l_l2) 492)
    (= (travel l_l4 l_l3) 421)
    (= (travel l_l4 l_l4) 200)
    (= (travel l_l4 l_l5) 541)
    (= (travel l_l4 l_l6) 652)
    (= (travel l_l4 l_l7) 444)
    (= (travel l_l4 l_l8) 435)
    (= (travel l_l4 l_start) 550)
    (= (travel l_l5 l_l1) 276)
    (= (travel l_l5 l_l2) 311)
    (= (travel l_l5 l_l3) 419)
    (= (travel l_l5 l_l4) 541)
    (= (travel l_l5 l_l5) 200)
    (= (travel l_l5 l_l6) 313)
    (= (travel l_l5 l_l7) 384)
    (= (travel l_l5 l_l8) 420)
    (= (travel l_l5 l_start) 220)
    (= (travel l_l6 l_l1) 387)
    (= (travel l_l6 l_l2) 423)
    (= (travel l_l6 l_l3) 530)
    (= (travel l_l6 l_l4) 652)
    (= (travel l_l6 l_l5) 313)
    (= (travel l_l6 l_l6) 200)
    (= (travel l_l6 l_l7) 495)
    (= (travel l_l6 l_l8) 531)
    (= (travel l_l6 l_start) 303)
    (= (travel l_l7 l_l1) 319)
    (= (travel l_l7 l_l2) 334)
    (= (travel l_l7 l_l3) 268)
    (= (travel l_l7 l_l4) 444)
    (= (travel l_l7 l_l5) 384)
    (= (travel l_l7 l_l6) 495)
    (= (travel l_l7 l_l7) 200)
    (= (travel l_l7 l_l8) 237)
    (= (travel l_l7 l_start) 393)
    (= (travel l_l8 l_l1) 356)
    (= (travel l_l8 l_l2) 370)
    (= (travel l_l8 l_l3) 231)
    (= (travel l_l8 l_l4) 435)
    (= (travel l_l8 l_l5) 420)
    (= (travel l_l8 l_l6) 531)
    (= (travel l_l8 l_l7) 237)
    (= (travel l_l8 l_l8) 200)
    (= (travel l_l8 l_start) 430)
    (= (travel l_start l_l1) 285)
    (= (travel l_start l_l2) 322)
    (= (travel l_start l_l3) 428)
    (= (travel l_start l_l4) 550)
    (= (travel l_start l_l5) 220)
    (= (travel l_start l_l6) 303)
    (= (travel l_start l_l7) 393)
    (= (travel l_start l_l8) 430)
    (= (travel l_start l_start) 200)
    (= (total-cost) 0)
  )
  (:goal (and (inhand o_item_1) (inhand o_item_2) (inhand o_item_3) (inhand o_item_4) (inhand o_item_5) (inhand o_item_6) (inhand o_item_7) (inhand o_item_8)))
  (:metric minimize (total-cost)))
