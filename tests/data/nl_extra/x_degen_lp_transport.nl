g3 1 1 0	# problem unknown
 12 9 1 0 9 	# vars, constraints, objectives, ranges, eqns
 0 0 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 0 0 0 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 30 12 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
n0
C1
n0
C2
n0
C3
n0
C4
n0
C5
n0
C6
n0
C7
n0
C8
n0
O0 0
n0
x12
0 0
1 0
2 0
3 0
4 0
5 0
6 0
7 0
8 0
9 0
10 0
11 0
r
4 20
4 30
4 25
4 15
4 25
4 20
4 15
4 15
4 50
b
2 0
2 0
2 0
2 0
2 0
2 0
2 0
2 0
2 0
2 0
2 0
2 0
k11
3
6
8
10
13
16
18
20
23
26
28
J0 4
0 1
1 1
2 1
3 1
J1 4
4 1
5 1
6 1
7 1
J2 4
8 1
9 1
10 1
11 1
J3 3
0 1
4 1
8 1
J4 3
1 1
5 1
9 1
J5 3
2 1
6 1
10 1
J6 3
3 1
7 1
11 1
J7 3
0 1
4 1
8 1
J8 3
1 2
5 2
9 2
G0 12
0 4
1 6
2 9
3 5
4 2
5 8
6 3
7 7
8 5
9 4
10 6
11 2
