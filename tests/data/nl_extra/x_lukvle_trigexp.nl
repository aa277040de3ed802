g3 1 1 0	# problem unknown
 20 18 1 0 18 	# vars, constraints, objectives, ranges, eqns
 18 1 0 0 0 0	# nonlinear constrs, objs; ccons: lin, nonlin, nd, nzlb
 0 0	# network constraints: nonlinear, linear
 20 20 20 	# nonlinear vars in constraints, objectives, both
 0 0 0 1	# linear network variables; functions; arith, flags
 0 0 0 0 0 	# discrete variables: binary, integer, nonlinear (b,c,o)
 54 20 	# nonzeros in Jacobian, obj. gradient
 0 0	# max name lengths: constraints, variables
 0 0 0 0 0	# common exprs: b,c,o,c1,o1
C0
o54
3
o2
n3
o5
v1
n3
o2
o41
o0
v1
o2
n-1
v2
o41
o0
v1
v2
o16
o2
v0
o44
o0
v0
o2
n-1
v1
C1
o54
3
o2
n3
o5
v2
n3
o2
o41
o0
v2
o2
n-1
v3
o41
o0
v2
v3
o16
o2
v1
o44
o0
v1
o2
n-1
v2
C2
o54
3
o2
n3
o5
v3
n3
o2
o41
o0
v3
o2
n-1
v4
o41
o0
v3
v4
o16
o2
v2
o44
o0
v2
o2
n-1
v3
C3
o54
3
o2
n3
o5
v4
n3
o2
o41
o0
v4
o2
n-1
v5
o41
o0
v4
v5
o16
o2
v3
o44
o0
v3
o2
n-1
v4
C4
o54
3
o2
n3
o5
v5
n3
o2
o41
o0
v5
o2
n-1
v6
o41
o0
v5
v6
o16
o2
v4
o44
o0
v4
o2
n-1
v5
C5
o54
3
o2
n3
o5
v6
n3
o2
o41
o0
v6
o2
n-1
v7
o41
o0
v6
v7
o16
o2
v5
o44
o0
v5
o2
n-1
v6
C6
o54
3
o2
n3
o5
v7
n3
o2
o41
o0
v7
o2
n-1
v8
o41
o0
v7
v8
o16
o2
v6
o44
o0
v6
o2
n-1
v7
C7
o54
3
o2
n3
o5
v8
n3
o2
o41
o0
v8
o2
n-1
v9
o41
o0
v8
v9
o16
o2
v7
o44
o0
v7
o2
n-1
v8
C8
o54
3
o2
n3
o5
v9
n3
o2
o41
o0
v9
o2
n-1
v10
o41
o0
v9
v10
o16
o2
v8
o44
o0
v8
o2
n-1
v9
C9
o54
3
o2
n3
o5
v10
n3
o2
o41
o0
v10
o2
n-1
v11
o41
o0
v10
v11
o16
o2
v9
o44
o0
v9
o2
n-1
v10
C10
o54
3
o2
n3
o5
v11
n3
o2
o41
o0
v11
o2
n-1
v12
o41
o0
v11
v12
o16
o2
v10
o44
o0
v10
o2
n-1
v11
C11
o54
3
o2
n3
o5
v12
n3
o2
o41
o0
v12
o2
n-1
v13
o41
o0
v12
v13
o16
o2
v11
o44
o0
v11
o2
n-1
v12
C12
o54
3
o2
n3
o5
v13
n3
o2
o41
o0
v13
o2
n-1
v14
o41
o0
v13
v14
o16
o2
v12
o44
o0
v12
o2
n-1
v13
C13
o54
3
o2
n3
o5
v14
n3
o2
o41
o0
v14
o2
n-1
v15
o41
o0
v14
v15
o16
o2
v13
o44
o0
v13
o2
n-1
v14
C14
o54
3
o2
n3
o5
v15
n3
o2
o41
o0
v15
o2
n-1
v16
o41
o0
v15
v16
o16
o2
v14
o44
o0
v14
o2
n-1
v15
C15
o54
3
o2
n3
o5
v16
n3
o2
o41
o0
v16
o2
n-1
v17
o41
o0
v16
v17
o16
o2
v15
o44
o0
v15
o2
n-1
v16
C16
o54
3
o2
n3
o5
v17
n3
o2
o41
o0
v17
o2
n-1
v18
o41
o0
v17
v18
o16
o2
v16
o44
o0
v16
o2
n-1
v17
C17
o54
3
o2
n3
o5
v18
n3
o2
o41
o0
v18
o2
n-1
v19
o41
o0
v18
v19
o16
o2
v17
o44
o0
v17
o2
n-1
v18
O0 0
o54
38
o2
n100
o5
o0
o2
n-1
v1
o5
v0
n2
n2
o5
o0
v0
n-1
n2
o2
n100
o5
o0
o2
n-1
v2
o5
v1
n2
n2
o5
o0
v1
n-1
n2
o2
n100
o5
o0
o2
n-1
v3
o5
v2
n2
n2
o5
o0
v2
n-1
n2
o2
n100
o5
o0
o2
n-1
v4
o5
v3
n2
n2
o5
o0
v3
n-1
n2
o2
n100
o5
o0
o2
n-1
v5
o5
v4
n2
n2
o5
o0
v4
n-1
n2
o2
n100
o5
o0
o2
n-1
v6
o5
v5
n2
n2
o5
o0
v5
n-1
n2
o2
n100
o5
o0
o2
n-1
v7
o5
v6
n2
n2
o5
o0
v6
n-1
n2
o2
n100
o5
o0
o2
n-1
v8
o5
v7
n2
n2
o5
o0
v7
n-1
n2
o2
n100
o5
o0
o2
n-1
v9
o5
v8
n2
n2
o5
o0
v8
n-1
n2
o2
n100
o5
o0
o2
n-1
v10
o5
v9
n2
n2
o5
o0
v9
n-1
n2
o2
n100
o5
o0
o2
n-1
v11
o5
v10
n2
n2
o5
o0
v10
n-1
n2
o2
n100
o5
o0
o2
n-1
v12
o5
v11
n2
n2
o5
o0
v11
n-1
n2
o2
n100
o5
o0
o2
n-1
v13
o5
v12
n2
n2
o5
o0
v12
n-1
n2
o2
n100
o5
o0
o2
n-1
v14
o5
v13
n2
n2
o5
o0
v13
n-1
n2
o2
n100
o5
o0
o2
n-1
v15
o5
v14
n2
n2
o5
o0
v14
n-1
n2
o2
n100
o5
o0
o2
n-1
v16
o5
v15
n2
n2
o5
o0
v15
n-1
n2
o2
n100
o5
o0
o2
n-1
v17
o5
v16
n2
n2
o5
o0
v16
n-1
n2
o2
n100
o5
o0
o2
n-1
v18
o5
v17
n2
n2
o5
o0
v17
n-1
n2
o2
n100
o5
o0
o2
n-1
v19
o5
v18
n2
n2
o5
o0
v18
n-1
n2
x20
0 -1.2
1 1.0
2 -1.2
3 1.0
4 -1.2
5 1.0
6 -1.2
7 1.0
8 -1.2
9 1.0
10 -1.2
11 1.0
12 -1.2
13 1.0
14 -1.2
15 1.0
16 -1.2
17 1.0
18 -1.2
19 1.0
r
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
4 8
b
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
3
k19
1
3
6
9
12
15
18
21
24
27
30
33
36
39
42
45
48
51
53
J0 3
0 0
1 4
2 2
J1 3
1 0
2 4
3 2
J2 3
2 0
3 4
4 2
J3 3
3 0
4 4
5 2
J4 3
4 0
5 4
6 2
J5 3
5 0
6 4
7 2
J6 3
6 0
7 4
8 2
J7 3
7 0
8 4
9 2
J8 3
8 0
9 4
10 2
J9 3
9 0
10 4
11 2
J10 3
10 0
11 4
12 2
J11 3
11 0
12 4
13 2
J12 3
12 0
13 4
14 2
J13 3
13 0
14 4
15 2
J14 3
14 0
15 4
16 2
J15 3
15 0
16 4
17 2
J16 3
16 0
17 4
18 2
J17 3
17 0
18 4
19 2
G0 20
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
12 0
13 0
14 0
15 0
16 0
17 0
18 0
19 0
