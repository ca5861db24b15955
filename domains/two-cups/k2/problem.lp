% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: two-cups  sha256: 24a5ad921433a8bee913f5039e1893738be8f4dce6941e7ddbcfc6213079e65f
% partition rank: 2  locations: 4  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_cup_1,l_l1).
at(o_cup_2,l_l2).
at(o_cup_3,l_l3).
bound(759).
end_regret(l_l1,34).
end_regret(l_l2,43).
end_regret(l_l3,0).
end_regret(l_start,0).
leg(l_l1,l_l2,210).
leg(l_l1,l_l3,305).
leg(l_l2,l_l1,210).
leg(l_l2,l_l3,296).
leg(l_l3,l_l1,305).
leg(l_l3,l_l2,296).
leg(l_start,l_l1,283).
leg(l_start,l_l2,293).
leg(l_start,l_l3,339).
regret(l_l1,l_l2,0).
regret(l_l1,l_l3,0).
regret(l_l2,l_l1,0).
regret(l_l2,l_l3,0).
regret(l_l3,l_l1,52).
regret(l_l3,l_l2,52).
regret(l_start,l_l1,30).
regret(l_start,l_l2,49).
regret(l_start,l_l3,0).
