name: !include /etc/passwd
