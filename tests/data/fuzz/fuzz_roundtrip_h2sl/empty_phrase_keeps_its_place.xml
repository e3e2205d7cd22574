<root><NP><NP/><DT text="a"/><DT text="b"/></NP></root>
