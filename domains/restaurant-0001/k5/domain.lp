% ASP domain (clingo 5) written by s3o (s3o_compile.emit)
% scene: restaurant-0001  sha256: 71561509bf7de10524ee9f506251322962d8e685de9794d01c60c4079be6f394
% partition rank: 5  locations: 5  goal objects: 6
% costs: integer tenths of a second; pickup cost 50
% parameters: K=5, budget_s=300.0, delta=5.0, gamma=20.0, generations=20, lambda=150.0, nav_noise_sigma=0.177, samples_per_sequence=200
% run: clingo domain.lp problem.lp
% --- locations the plan must visit; objects lying at the start are picked first ---
target(L) :- at(O,L), not start(L).
node(L) :- start(L).
node(L) :- target(L).

% --- a Hamiltonian path from the start over the targets ---
{ next(A,B) : node(A), A != B } = 1 :- target(B).
:- node(A), #count { B : next(A,B) } > 1.
reach(S) :- start(S).
reach(B) :- reach(A), next(A,B).
:- target(L), not reach(L).

% --- cost = constant lower bound + regrets (tight cores for usc) ---
minin(B,M) :- target(B), M = #min { C,A : leg(A,B,C), node(A), A != B }.
#minimize { C-M,A,B : next(A,B), leg(A,B,C), minin(B,M) }.
#minimize { M,B,in : minin(B,M) }.
#minimize { D,O,pick : at(O,_), pickup_cost(D) }.
#heuristic next(A,B) : leg(A,B,C), minin(B,C). [1,true]

% --- the plan in step order ---
npick(L,K) :- node(L), K = #count { O : at(O,L) }.
visit(S,0) :- start(S).
visit(B,N+1) :- visit(A,N), next(A,B).
hops(A,B,1) :- next(A,B), not via(A,B,_,_,_).
hops(A,B,H) :- next(A,B), H = #max { I : via(A,B,I,_,_) }, via(A,B,_,_,_).
done(S,K) :- start(S), npick(S,K).
done(B,P+H+K) :- done(A,P), next(A,B), hops(A,B,H), npick(B,K).
step(P+1,goto(A,B)) :- done(A,P), next(A,B), not via(A,B,_,_,_).
step(P+I,goto(X,Y)) :- done(A,P), next(A,B), via(A,B,I,X,Y).
step(P+H+I,pickup(O,B)) :- done(A,P), next(A,B), hops(A,B,H), at(O,B),
                           I = #count { O2 : at(O2,B), O2 <= O }.
step(I,pickup(O,S)) :- start(S), at(O,S), I = #count { O2 : at(O2,S), O2 <= O }.
#show step/2.
#show visit/2.
