% ASP problem (clingo 5) written by s3o (s3o_compile.emit)
% scene: two-cups  sha256: 24a5ad921433a8bee913f5039e1893738be8f4dce6941e7ddbcfc6213079e65f
% partition rank: 1  locations: 3  goal objects: 3
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% travel satisfies the triangle inequality: every leg is one goto
start(l_start).
pickup_cost(50).
at(o_cup_1,l_l1).
at(o_cup_2,l_l1).
at(o_cup_3,l_l2).
bound(587).
end_regret(l_l1,53).
end_regret(l_l2,0).
end_regret(l_start,15).
leg(l_l1,l_l2,301).
leg(l_l2,l_l1,301).
leg(l_start,l_l1,286).
leg(l_start,l_l2,339).
regret(l_l1,l_l2,0).
regret(l_l2,l_l1,0).
regret(l_start,l_l1,0).
regret(l_start,l_l2,0).
