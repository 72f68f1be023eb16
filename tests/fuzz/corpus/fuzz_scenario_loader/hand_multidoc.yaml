--- 
name: first
--- 
name: second
...
